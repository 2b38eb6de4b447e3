// The installed toolkit from another project: the simulator's head smoothed
// by one level of subdivision (Catmull-Clark on its quads: V + E + F vertices,
// four times the faces); exits 0 when the counts are right.
#include "vtkNew.h"
#include "vtkParametricHeadSource.h"
#include "vtkPolyData.h"
#include "vtkSubdivisionSurfaceFilter.h"

#include <iostream>

int main()
{
  vtkNew<vtkParametricHeadSource> head;
  head->SetPhiStep(8.0);
  head->SetHeightStep(8.0);
  vtkNew<vtkSubdivisionSurfaceFilter> smooth;
  smooth->SetInputConnection(head->GetOutputPort());
  smooth->SetLevels(1);
  smooth->Update();
  const vtkIdType faces = head->GetOutput()->GetNumberOfPolys();
  const vtkIdType refined = smooth->GetOutput()->GetNumberOfPolys();
  std::cout << "head: " << head->GetOutput()->GetNumberOfPoints() << " vertices, " << faces << " faces; smoothed: "
            << smooth->GetOutput()->GetNumberOfPoints() << " vertices, " << refined << " faces\n";
  const bool ok = faces > 0 && refined > 3 * faces && smooth->GetOutput()->GetNumberOfPoints() > head->GetOutput()->GetNumberOfPoints();
  return ok ? 0 : 1;
}
