load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "depth_renderer_test",
    srcs = ["depth_renderer_test.cc"],
    deps = [
        "//geometry:primitives",
        "//perception/camera:point_cloud",
        "//perception/synthetic:depth_renderer",
        "//third_party/eigen",
    ],
)
