load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "camera_test",
    srcs = ["camera_test.cc"],
    deps = [
        "//perception/camera:depth_image",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//perception/camera:point_cloud",
        "//third_party/eigen",
    ],
)
