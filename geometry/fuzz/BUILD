# Fuzz targets of the mesh loader, one per format (tools/fuzz/run.sh runs them under
# --config=fuzz; here each is a regression test of its corpus).
load("//tools/skylark:fuzz.bzl", "pb_cc_fuzzer")

package(default_visibility = ["//visibility:private"])

[pb_cc_fuzzer(
    name = "mesh_%s_fuzzer" % fmt,
    srcs = ["mesh_fuzzer.cc"],
    copts = ["-DPB_FUZZ_FORMAT=\\\"%s\\\"" % fmt],
    corpus = glob(["corpus/%s/**" % fmt]),
    corpus_dirs = ["geometry/fuzz/corpus/%s" % fmt],
    deps = [
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:mesh_repair",
        "//geometry:self_intersections",
    ],
) for fmt in ["obj", "stl", "ply", "off", "gltf", "glb"]]
