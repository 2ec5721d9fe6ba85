#pragma once
// A synthetic in-hand sequence written as a recording (camera/frame_directory.h): the frames
// a sensor would deliver, every frame's exact item mask under mask/, and the ground truth the
// benchmarks score against in ground_truth.json:
//   {"format": "packbot-inhand-truth/1", "item_id": ..., "seed": ..., "num_frames": N,
//    "regrasps": R, "frames": [{"index": i, "T_camera_item": {pose}, "grasp": g,
//    "handover": false}, ...]}

#include <string>

#include "perception/camera/frame_directory.h"
#include "perception/synthetic/inhand_sequence.h"

namespace packbot::perception {

/// The camera file of a sequence (its intrinsics and fps, depth in 0.1 mm units).
CameraFile InHandCameraFile(const InHandSequence& sequence);

/// Renders frame `index` and writes its colour, depth and mask. Safe to call for different
/// frames from several threads. Throws like WriteRecordedFrame and InHandSequence::Render.
void WriteInHandFrame(const std::string& dir, const InHandSequence& sequence, int index);

/// Writes camera.json and ground_truth.json (atomically) for `sequence` of item `item_id`.
void WriteInHandGroundTruth(const std::string& dir, const InHandSequence& sequence, const std::string& item_id);

}  // namespace packbot::perception
