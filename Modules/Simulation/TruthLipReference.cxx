#include "TruthLipReference.h"

#include "RegisteredVertexTruth.h"

#include <memory>

namespace articulate
{
synthesis::LipReference TruthLipReference(const std::string& corpus)
{
  auto truth = std::make_shared<RegisteredVertexTruth>(corpus);
  return [truth](const synthesis::FrameRow& frame, const std::vector<Eigen::Index>& lips) -> Eigen::MatrixXd {
    if (frame.Frame >= truth->GetNumberOfFrames(frame.Sequence))
    {
      return Eigen::MatrixXd();
    }
    return truth->TruePositions(frame.Sequence, frame.Frame, std::vector<long long>(lips.begin(), lips.end()));
  };
}
} // namespace articulate
