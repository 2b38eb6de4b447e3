/**
 * @file ArticulateFigureFiles.h
 * @brief What the figure writers of Views share: a render window saved to a PNG atomically, categorical colours.
 *
 * Not wrapped: a plain C++ helper of Views.
 */
#ifndef ArticulateFigureFiles_h
#define ArticulateFigureFiles_h

#include "ArticulateImageFiles.h"
#include "vtkChart.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <array>     // For std::array
#include <cmath>     // For std::fmod
#include <stdexcept> // For std::runtime_error
#include <string>    // For std::string

namespace articulate
{
namespace figures
{
/// The window's pixels to a PNG; the file appears whole or not at all.
inline void SaveWindow(vtkRenderWindow* window, const std::string& file)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  WritePNGImage(grab->GetOutput(), file);
}

/**
 * One off-screen window for every figure a writer draws: each X connection
 * a window opens and closes is a chance for the X server to refuse the next
 * one under load (measured under Xvfb with both cores busy: "bad X server
 * connection" or a crash in XSync in one run of five when three windows
 * were opened in turn; none in 40 with one window).
 */
inline vtkSmartPointer<vtkRenderWindow> NewFigureWindow(int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  return window;
}

/// The window shows `renderer` alone (its renderers before are removed).
inline void ShowRenderer(vtkRenderWindow* window, vtkRenderer* renderer)
{
  window->GetRenderers()->RemoveAllItems();
  window->AddRenderer(renderer);
}

/// The window shows `chart` alone, on white, in a 2D scene of its own.
inline void ShowChart(vtkRenderWindow* window, vtkChart* chart)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(chart);
  actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(actor);
  ShowRenderer(window, renderer);
}

/// Colour i of n (RGB in [0, 1]): hues spread by the golden angle, so that
/// neighbouring categories differ, at full saturation and a mid value.
inline std::array<double, 3> CategoryColour(int i)
{
  const double hue = std::fmod(0.61803398875 * i, 1.0) * 6.0;
  const double value = 0.85, saturation = 0.8;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - static_cast<int>(hue);
  const double p = value * (1 - saturation), q = value * (1 - saturation * f), t = value * (1 - saturation * (1 - f));
  switch (sector)
  {
    case 0: return { value, t, p };
    case 1: return { q, value, p };
    case 2: return { p, value, t };
    case 3: return { p, q, value };
    case 4: return { t, p, value };
    default: return { value, p, q };
  }
}
} // namespace figures
} // namespace articulate

#endif
