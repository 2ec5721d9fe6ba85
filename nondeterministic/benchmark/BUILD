load("//tools/skylark:cc.bzl", "pb_cc_binary")

package(default_visibility = ["//visibility:private"])

# Fig. 3.14 (artificial oracle): oracle calls and verification time vs n. Not a test.
#   bazel run -c opt //nondeterministic/benchmark:ndop_artificial_bench -- 20 12
pb_cc_binary(
    name = "ndop_artificial_bench",
    srcs = ["ndop_artificial_bench.cc"],
    deps = [
        "//nondeterministic:cdg",
        "//nondeterministic:coverage",
    ],
)
