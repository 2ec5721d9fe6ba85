#include "perception/synthetic/inhand_recording.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "geometry/atomic_file.h"
#include "geometry/pose.h"

namespace packbot::perception {

CameraFile InHandCameraFile(const InHandSequence& sequence) {
  CameraFile camera;
  camera.intrinsics = sequence.options().intrinsics;
  camera.fps = sequence.options().fps;
  camera.depth_scale_m = 1e-4;
  return camera;
}

void WriteInHandFrame(const std::string& dir, const InHandSequence& sequence, int index) {
  const InHandFrame frame = sequence.Render(index);
  WriteRecordedFrame(dir, index, InHandCameraFile(sequence), frame.colour, frame.depth, frame.ItemMask());
}

void WriteInHandGroundTruth(const std::string& dir, const InHandSequence& sequence, const std::string& item_id) {
  WriteCameraFile(dir, InHandCameraFile(sequence));
  std::ostringstream out;
  out << "{\n  \"format\": \"packbot-inhand-truth/1\",\n  \"item_id\": " << nlohmann::json(item_id).dump()
      << ",\n  \"seed\": " << sequence.options().seed << ",\n  \"num_frames\": " << sequence.num_frames()
      << ",\n  \"regrasps\": " << sequence.num_regrasps() << ",\n  \"frames\": [";
  // Grasp and handover from the script, without rendering.
  for (int i = 0; i < sequence.num_frames(); ++i) {
    const InHandSequence::Script s = sequence.ScriptAt(i);
    out << (i ? ",\n" : "\n") << "    {\"index\": " << i << ", \"T_camera_item\": "
        << geometry::PoseToJson(sequence.T_camera_item(i)) << ", \"grasp\": " << s.grasp
        << ", \"handover\": " << (s.handover ? "true" : "false") << "}";
  }
  out << "\n  ]\n}\n";
  geometry::WriteFileAtomically((std::filesystem::path(dir) / "ground_truth.json").string(), out.str(),
                                "ground truth");
}

}  // namespace packbot::perception
