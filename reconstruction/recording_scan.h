#pragma once
// Scanning a recording on disk (camera/frame_directory.h): the item annotated in frame 0's
// mask, BackFlow segments every frame (or the recording's own masks are used, for a run on
// ground truth), the masks go to a directory as PNGs, and the reconstruction reads the
// frames it needs back (scan_pipeline.h). A contact sheet shows the masks over the frames.

#include <string>
#include <vector>

#include "perception/backflow/backflow.h"
#include "reconstruction/scan_pipeline.h"

namespace packbot::reconstruction {

enum class MaskSource {
  /// BackFlow from mask/000000.png.
  kBackFlow,
  /// The recording's mask/NNNNNN.png of every frame (ground truth for synthetic data).
  kRecorded,
};

/// "backflow", "recorded"; ParseMaskSource throws std::invalid_argument listing the names.
const char* MaskSourceName(MaskSource source);
MaskSource ParseMaskSource(const std::string& name);

struct RecordingScanOptions {
  MaskSource masks = MaskSource::kBackFlow;
  perception::BackFlowOptions backflow;
  ScanOptions scan;
  /// Frames 0 .. max_frames - 1 only (0: all).
  int max_frames = 0;
};

struct RecordingScanResult {
  int num_frames = 0;
  /// Segmenting every frame (BackFlow; 0 for recorded masks).
  double segmentation_s = 0.0;
  ScanResult scan;
};

/// Scans `recording_dir`, writing one mask per frame to `masks_dir`/NNNNNN.png (created;
/// masks of an earlier scan there are removed first).
/// Throws std::runtime_error with a message naming the file for a missing camera.json,
/// frame or frame-0 mask, an image whose size differs from camera.json's, an empty frame-0
/// mask, a masks_dir that cannot be written, and whatever ScanItem throws.
RecordingScanResult ScanRecording(const std::string& recording_dir, const std::string& masks_dir,
                                  const RecordingScanOptions& options = {}, const ScanProgress& progress = {});

/// A PNG of `tiles` frames spread over frames 0 .. frames - 1, `columns` per row, each
/// `tile_width_px` wide: the item's mask bright with a green outline, the rest darkened.
/// Throws std::runtime_error naming a file that cannot be read or written.
void WriteMaskContactSheet(const std::string& recording_dir, const std::string& masks_dir, const std::string& png_path,
                           int frames, int tiles = 24, int columns = 6, int tile_width_px = 160);

}  // namespace packbot::reconstruction
