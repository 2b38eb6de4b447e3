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
#include "vtkCallbackCommand.h"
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

/// An inner object of a class that reports its failure once through its own
/// ErrorMessage: its VTK messages would only repeat it.
inline void QuietMessages(vtkObject* object)
{
  vtkCallbackCommand* quiet = vtkCallbackCommand::New();
  ObserveMessages(object, quiet);
  quiet->Delete();
}

/// A part of `self`'s progress: the inner algorithm's fraction mapped to
/// [from, to] and sent as `self`'s ProgressEvent.
inline void ForwardProgress(vtkObject* self, vtkAlgorithm* inner, double from, double to)
{
  struct Span
  {
    vtkObject* Self;
    double From, To;
  };
  vtkCallbackCommand* forward = vtkCallbackCommand::New();
  forward->SetClientData(new Span{ self, from, to });
  forward->SetClientDataDeleteCallback([](void* data) { delete static_cast<Span*>(data); });
  forward->SetCallback([](vtkObject*, unsigned long, void* data, void* call) {
    const auto* span = static_cast<Span*>(data);
    double fraction = span->From + (span->To - span->From) * *static_cast<double*>(call);
    span->Self->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
  });
  inner->AddObserver(vtkCommand::ProgressEvent, forward);
  forward->Delete();
}
} // namespace articulate

#endif
