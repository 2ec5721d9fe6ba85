// bench_scanning: Table 4.1's segmentation protocol on our synthetic in-hand sequences:
// BackFlow and the baselines on the same frames, per sequence and overall, with frames per
// second and a per-sequence IoU plot.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "geometry/atomic_file.h"
#include "geometry/image_io.h"
#include "packing/benchmark/line_plot.h"
#include "packing/benchmark/parallel_for.h"
#include "packing/items/item_library.h"
#include "packing/pack_item.h"
#include "perception/backflow/segmentation_study.h"
#include "perception/synthetic/inhand_dataset.h"
#include "perception/camera/pinhole_camera.h"
#include "reconstruction/icp_registration.h"
#include "reconstruction/model_study.h"
#include "tools/cli_util.h"

namespace {

using namespace packbot;

constexpr char kDescription[] = R"(bench_scanning [options]

Table 4.1's protocol on our synthetic in-hand sequences (inhandgen's): each sequence is cut
into sub-sequences of --length frames; every method gets the true mask of a sub-sequence's
first frame and is scored on the others (IoU, false positives and false negatives over the
union; means over all scored frames). Every method sees the same frames. A method that
throws fails its whole sub-sequence (IoU 0 on each of its frames, also those before the
failure; the cause printed).

Methods: backflow (Sec. 4.3.1 with our changes, perception/backflow/backflow.h),
colour_gmm (per-pixel colour GMMs from the first frame within the depth cut-off: our
stand-in for the seed's skin-pixel segmentation), grabcut (OpenCV GrabCut on each frame
from the previous mask).

--models truth,backflow,... adds Table 4.2's protocol: every frame of each sequence is
segmented from the true first-frame mask (truth: the exact masks, the registration alone),
the item reconstructed (keyframes, SIFT + RANSAC / ICP, pose graph, 2 mm fusion, Poisson;
reconstruction/scan_pipeline.h), and the one-sided Hausdorff distance of 20,000 samples of
the fused cloud (the seed's measure) and of the mesh to the true mesh printed relative to
its bounding-box diagonal (max / mean / RMS). A method whose segmentation or reconstruction
throws is a failure with its cause; the means are over the models made, beside their count.
--only-models skips Table 4.1.

Exit status: 0 ok (whatever the scores), 1 the bench could not run, 2 bad arguments.)";

struct Job {
  size_t sequence = 0;
  int first_frame = 0;
};

void RunModelTable(const std::vector<perception::InHandSequenceSpec>& specs,
                   const std::vector<perception::InHandSequence>& sequences,
                   const std::vector<std::optional<perception::SegmenterKind>>& models, int threads) {
  const size_t m = models.size();
  std::vector<reconstruction::ModelScore> scores(sequences.size() * m);
  std::mutex print;
  int done = 0;
  std::fprintf(stderr, "Table 4.2: %zu sequences x %zu mask sources, %d threads\n", sequences.size(), m, threads);
  packing::ParallelFor(static_cast<int>(scores.size()), threads, [&](int j) {
    scores[j] = reconstruction::ScoreModel(sequences[j / m], models[j % m]);
    std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "[%d/%zu] %s %s: %s\n", ++done, scores.size(), specs[j / m].item_id.c_str(),
                 scores[j].method.c_str(), scores[j].ok ? "model made" : scores[j].error.c_str());
  });
  std::printf("Table 4.2 protocol: one-sided Hausdorff distance to the true mesh, of its bounding-box diagonal "
              "(20,000 samples)\n");
  std::printf("%-26s %-10s %9s %6s %23s %23s %8s %8s\n", "sequence", "masks", "keyframes", "closed",
              "cloud max/mean/RMS", "mesh max/mean/RMS", "segm. s", "recon. s");
  for (size_t j = 0; j < scores.size(); ++j) {
    const reconstruction::ModelScore& r = scores[j];
    if (!r.ok) {
      std::printf("%-26s %-10s FAILED: %s\n", specs[j / m].item_id.c_str(), r.method.c_str(), r.error.c_str());
      continue;
    }
    std::printf("%-26s %-10s %4d/%-4d %6s   %.3f / %.4f / %.4f   %.3f / %.4f / %.4f %8.1f %8.1f\n",
                specs[j / m].item_id.c_str(), r.method.c_str(), r.joined_keyframes, r.keyframes, r.closed ? "yes" : "no",
                r.cloud.MaxRelative(), r.cloud.MeanRelative(), r.cloud.RmsRelative(), r.mesh.MaxRelative(),
                r.mesh.MeanRelative(), r.mesh.RmsRelative(), r.segmentation_s, r.reconstruction_s);
  }
  std::printf("means over the models made (seed, Table 4.2: BackFlow 0.195 / 0.014 / 0.017, OSVOS 0.427 / 0.024 / 0.031)\n");
  for (size_t k = 0; k < m; ++k) {
    double cmax = 0, cmean = 0, crms = 0, mmax = 0, mmean = 0, mrms = 0;
    int made = 0, closed = 0;
    for (size_t s = 0; s < sequences.size(); ++s) {
      const reconstruction::ModelScore& r = scores[s * m + k];
      if (!r.ok) continue;
      ++made;
      closed += r.closed;
      cmax += r.cloud.MaxRelative(), cmean += r.cloud.MeanRelative(), crms += r.cloud.RmsRelative();
      mmax += r.mesh.MaxRelative(), mmean += r.mesh.MeanRelative(), mrms += r.mesh.RmsRelative();
    }
    const double n = std::max(1, made);
    std::printf("  %-10s models made %d of %zu (closed %d): cloud %.3f / %.4f / %.4f, mesh %.3f / %.4f / %.4f\n",
                scores[k].method.c_str(), made, sequences.size(), closed, cmax / n, cmean / n, crms / n, mmax / n,
                mmean / n, mrms / n);
  }
  std::printf("\n");
}

int Run(int argc, char** argv) {
  CLI::App app{kDescription, "bench_scanning"};
  std::string sequences_flag, methods_flag = "backflow,colour_gmm,grabcut", png, library_path;
  int width = 640, length = 100, max_subsequences = 0, threads = 2;
  app.add_option("--sequences", sequences_flag, "item ids of the default sequences to run (default: all 13)");
  app.add_option("--methods", methods_flag, "comma-separated methods")->capture_default_str();
  app.add_option("--width", width, "image width (height 3/4 of it; 640 is the SR300's)")->capture_default_str();
  app.add_option("--length", length, "frames per sub-sequence")->capture_default_str();
  app.add_option("--max-subsequences", max_subsequences, "at most this many sub-sequences per sequence (0: all)");
  app.add_option("--threads", threads, "sub-sequences scored in parallel")->capture_default_str();
  app.add_option("--png", png, "write the per-sequence IoU plot here");
  app.add_option("--library", library_path, "items.json (default: the shipped library)");
  std::string models_flag;
  bool only_models = false;
  app.add_option("--models", models_flag, "Table 4.2: comma-separated mask sources (truth, backflow, colour_gmm, grabcut)");
  app.add_flag("--only-models", only_models, "run Table 4.2 only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::vector<perception::SegmenterKind> kinds;
  for (const std::string& name : tools::SplitIds(methods_flag)) {
    bool found = false;
    for (auto k : {perception::SegmenterKind::kBackFlow, perception::SegmenterKind::kColourGmm,
                   perception::SegmenterKind::kGrabCut}) {
      if (name == perception::SegmenterName(k)) kinds.push_back(k), found = true;
    }
    if (!found) {
      std::cerr << "bench_scanning: unknown method '" << name << "' (backflow, colour_gmm, grabcut)\n";
      return 2;
    }
  }
  std::vector<std::optional<perception::SegmenterKind>> models;
  for (const std::string& name : tools::SplitIds(models_flag)) {
    bool found = name == "truth";
    if (found) models.push_back(std::nullopt);
    for (auto k : {perception::SegmenterKind::kBackFlow, perception::SegmenterKind::kColourGmm,
                   perception::SegmenterKind::kGrabCut}) {
      if (name == perception::SegmenterName(k)) models.push_back(k), found = true;
    }
    if (!found) {
      std::cerr << "bench_scanning: unknown --models source '" << name << "' (truth, backflow, colour_gmm, grabcut)\n";
      return 2;
    }
  }
  if (only_models && models.empty()) {
    std::cerr << "bench_scanning: --only-models needs --models\n";
    return 2;
  }
  if (kinds.empty() || width < 64 || width > 4096 || width % 4 != 0 || length < 2 || threads < 1) {
    std::cerr << "bench_scanning: need methods, --width a multiple of 4 in [64, 4096], --length >= 2, --threads >= 1\n";
    return 2;
  }
  std::vector<perception::InHandSequenceSpec> specs = perception::DefaultInHandSequences();
  if (!sequences_flag.empty()) {
    std::vector<perception::InHandSequenceSpec> chosen;
    for (const std::string& id : tools::SplitIds(sequences_flag)) {
      bool found = false;
      for (const auto& s : specs) {
        if (s.item_id == id) chosen.push_back(s), found = true;
      }
      if (!found) {
        std::cerr << "bench_scanning: '" << id << "' is not a default sequence (inhandgen --list)\n";
        return 2;
      }
    }
    specs = chosen;
  }
  if (!png.empty()) {
    try {
      geometry::CheckFileWritable(tools::ResolveUserPath(png), "plot (--png)");
    } catch (const std::exception& e) {
      std::cerr << "bench_scanning: " << e.what() << "\n";
      return 2;
    }
  }
  std::vector<perception::InHandSequence> sequences;
  try {
    const packing::ItemLibrary library = packing::LoadItemLibrary(
        library_path.empty() ? "tests/data/items/items.json" : tools::ResolveUserPath(library_path));
    for (const auto& spec : specs) {
      const packing::PackItem item = packing::LoadOrder(library, {spec.item_id}).front();
      perception::InHandSequenceOptions o;
      o.num_frames = spec.num_frames;
      o.seed = spec.seed;
      o.intrinsics = perception::Sr300LikeIntrinsics(width);
      sequences.emplace_back(*item.mesh, spec.texture, o);
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_scanning: " << e.what() << "\n";
    return 1;
  }
  if (!models.empty()) {
    RunModelTable(specs, sequences, models, threads);
    if (only_models) return 0;
  }
  std::vector<Job> jobs;
  for (size_t s = 0; s < sequences.size(); ++s) {
    std::vector<int> starts = perception::SubsequenceStarts(sequences[s].num_frames(), length);
    if (max_subsequences > 0 && static_cast<int>(starts.size()) > max_subsequences) starts.resize(max_subsequences);
    for (int f : starts) jobs.push_back({s, f});
  }
  for (size_t s = 0; s < sequences.size(); ++s) {
    bool any = false;
    for (const Job& job : jobs) any |= job.sequence == s;
    if (!any) {
      std::cerr << "bench_scanning: " << specs[s].item_id << " has " << sequences[s].num_frames()
                << " frames, fewer than one sub-sequence of --length " << length << "\n";
      return 2;
    }
  }
  std::vector<std::vector<perception::SubsequenceScore>> results(jobs.size());
  std::mutex print;
  int done = 0;
  std::fprintf(stderr, "%zu sequences, %zu sub-sequences of %d frames at %d x %d, %zu methods, %d threads\n",
               sequences.size(), jobs.size(), length, width, width * 3 / 4, kinds.size(), threads);
  packing::ParallelFor(static_cast<int>(jobs.size()), threads, [&](int j) {
    const Job& job = jobs[static_cast<size_t>(j)];
    const std::vector<perception::SubsequenceScore> scores =
        perception::ScoreSubsequence(sequences[job.sequence], job.first_frame, length, kinds);
    std::lock_guard<std::mutex> lock(print);
    results[static_cast<size_t>(j)] = scores;
    std::string line;
    for (const auto& s : scores) {
      char buffer[96];
      std::snprintf(buffer, sizeof(buffer), "  %s %.1f%%%s", perception::SegmenterName(s.kind),
                    100.0 * s.iou_sum / s.frames_scored, s.error.empty() ? "" : " FAILED");
      line += buffer;
    }
    std::fprintf(stderr, "[%d/%zu] %s frames %d-%d%s\n", ++done, jobs.size(), specs[job.sequence].item_id.c_str(),
                 job.first_frame, job.first_frame + length - 1, line.c_str());
  });
  // Tables: per sequence and overall, means over scored frames.
  std::vector<std::map<int, perception::MethodTotals>> per_sequence(sequences.size());
  std::map<int, perception::MethodTotals> overall;
  std::vector<std::string> errors;
  for (size_t j = 0; j < jobs.size(); ++j) {
    for (const auto& s : results[j]) {
      per_sequence[jobs[j].sequence][static_cast<int>(s.kind)].Add(s);
      overall[static_cast<int>(s.kind)].Add(s);
      if (!s.error.empty()) {
        errors.push_back(specs[jobs[j].sequence].item_id + " from frame " + std::to_string(s.first_frame) + ", " +
                         perception::SegmenterName(s.kind) + ": " + s.error);
      }
    }
  }
  std::printf("Table 4.1 protocol: %zu sequences, %zu sub-sequences of %d frames (first annotated), %d x %d\n",
              sequences.size(), jobs.size(), length, width, width * 3 / 4);
  std::printf("%-26s", "sequence");
  for (auto k : kinds) std::printf(" %21s", perception::SegmenterName(k));
  std::printf("\n%-26s", "");
  for (size_t k = 0; k < kinds.size(); ++k) std::printf(" %7s %6s %6s", "IoU %", "FP %", "FN %");
  std::printf("\n");
  auto row = [&](const std::string& name, std::map<int, perception::MethodTotals>& totals) {
    std::printf("%-26s", name.c_str());
    for (auto k : kinds) {
      const perception::MethodTotals& t = totals[static_cast<int>(k)];
      if (t.empty()) {
        std::printf(" %7s %6s %6s", "n/a", "", "");  // no full sub-sequence
        continue;
      }
      std::printf(" %7.1f %6.1f %6.1f", 100 * t.MeanIou(), 100 * t.MeanFalsePositive(), 100 * t.MeanFalseNegative());
    }
    std::printf("\n");
  };
  for (size_t s = 0; s < sequences.size(); ++s) row(specs[s].item_id, per_sequence[s]);
  row("overall (all frames)", overall);
  std::printf("%-26s", "mean of sequences");
  for (auto k : kinds) {
    std::vector<perception::MethodTotals> of_kind;
    for (auto& p : per_sequence) of_kind.push_back(p[static_cast<int>(k)]);
    std::printf(" %7.1f %13s", 100 * perception::MeanOfMeanIou(of_kind), "");
  }
  std::printf("\n\nframes per second (wall time of the frames segmented; %d workers, OpenCV may add threads):", threads);
  for (auto k : kinds) {
    std::printf("  %s %.2f", perception::SegmenterName(k), overall[static_cast<int>(k)].FramesPerSecond());
  }
  std::printf("\nfailed sub-sequences:");
  for (auto k : kinds) std::printf("  %s %d of %d", perception::SegmenterName(k), overall[static_cast<int>(k)].failed,
                                   overall[static_cast<int>(k)].subsequences);
  std::printf("\n");
  for (const std::string& e : errors) std::printf("  %s\n", e.c_str());
  if (!png.empty()) {
    std::vector<packing::PlotSeries> series;
    const std::array<std::array<std::uint8_t, 3>, 3> colours = {{{200, 30, 30}, {30, 120, 200}, {40, 160, 60}}};
    for (size_t k = 0; k < kinds.size(); ++k) {
      packing::PlotSeries line;
      line.rgb = colours[k % 3];
      for (size_t s = 0; s < sequences.size(); ++s) {
        line.x.push_back(static_cast<double>(s));
        line.y.push_back(100.0 * per_sequence[s][static_cast<int>(kinds[k])].MeanIou());
      }
      series.push_back(line);
    }
    packing::PlotOptions po;
    po.x_min = 0;
    po.x_max = std::max<double>(1, sequences.size() - 1);
    po.x_tick = 1;
    po.y_min = 0;
    po.y_max = 100;
    try {
      geometry::WritePng(packing::RenderLinePlot(series, po), tools::ResolveUserPath(png));
      std::printf("plot: %s (x: sequences in table order; y: IoU 0-100 %%; red %s", png.c_str(),
                  perception::SegmenterName(kinds[0]));
      if (kinds.size() > 1) std::printf(", blue %s", perception::SegmenterName(kinds[1]));
      if (kinds.size() > 2) std::printf(", green %s", perception::SegmenterName(kinds[2]));
      std::printf(")\n");
    } catch (const std::exception& e) {
      std::cerr << "bench_scanning: " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  packbot::reconstruction::SilencePclMessages();
  return Run(argc, argv);
}
