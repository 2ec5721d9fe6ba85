# Fuzzing support: the fuzz build switch and the replay driver that turns every fuzz target
# into a regression test of its corpus and past findings outside --config=fuzz.
package(default_visibility = ["//visibility:private"])

exports_files(["run.sh", "replay_test.sh"], visibility = ["//:__subpackages__"])

# True under --config=fuzz (clang, libFuzzer, ASan + UBSan; .bazelrc).
config_setting(
    name = "fuzzing",
    define_values = {"fuzz": "1"},
    visibility = ["//:__subpackages__"],
)

# main() for fuzz targets outside --config=fuzz: runs LLVMFuzzerTestOneInput once on every
# file named (directories: every file in them, sorted).
cc_library(
    name = "replay_main",
    testonly = True,
    srcs = ["replay_main.cc"],
    copts = ["-std=c++20"],
    visibility = ["//:__subpackages__"],
)
