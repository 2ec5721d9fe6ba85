load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "tcp_stream_test",
    srcs = ["tcp_stream_test.cc"],
    deps = ["//robot/drivers/net:tcp_stream"],
)
