#include "vtkCorpusStage.h"

void vtkCorpusStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Corpus: " << this->Corpus << "\n";
  os << indent << "Warnings: " << this->Warnings.size() << "\n";
  os << indent << "Notes: " << this->Notes.size() << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
