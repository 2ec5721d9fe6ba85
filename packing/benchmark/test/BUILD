load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "execution_protocol_test",
    srcs = ["execution_protocol_test.cc"],
    deps = ["//packing/benchmark:execution_protocol"],
)
