/**
 * @file ArticulateAlgorithmErrors.h
 * @brief One way for the toolkit's algorithms to fail: a message, an ErrorEvent, a 0 from the request.
 *
 * A filter's work runs inside RunReportingErrors: a std::exception thrown
 * anywhere in it becomes the filter's ErrorMessage and a VTK error of the
 * filter (vtkErrorWithObjectMacro: an ErrorEvent that observers receive with
 * the message as call data, printed only when nobody observes it), and the
 * request returns 0 so that the pipeline stops. A command observes ErrorEvent
 * on the objects it runs instead of silencing VTK for the whole process.
 */
#ifndef ArticulateAlgorithmErrors_h
#define ArticulateAlgorithmErrors_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkObject.h"

#include <exception> // For std::exception
#include <string>    // For std::string

namespace articulate
{
template <typename Step>
int RunReportingErrors(vtkObject* self, std::string& message, Step&& step)
{
  message.clear();
  try
  {
    step();
    return 1;
  }
  catch (const std::exception& e)
  {
    message = e.what();
    vtkErrorWithObjectMacro(self, << message);
    return 0;
  }
}
/**
 * Sends the object's error and warning events (and its executive's, for an
 * algorithm) to `observer`: VTK then prints none of them. Used where the
 * object's ErrorMessage says what went wrong once (a command's one line, a
 * class that runs inner filters), never to silence VTK for the process.
 */
inline void ObserveMessages(vtkObject* object, vtkCommand* observer)
{
  object->AddObserver(vtkCommand::ErrorEvent, observer);
  object->AddObserver(vtkCommand::WarningEvent, observer);
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    algorithm->GetExecutive()->AddObserver(vtkCommand::WarningEvent, observer);
  }
}
} // namespace articulate

#endif
