load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "camera_test",
    srcs = ["camera_test.cc"],
    deps = [
        "//geometry:image_io",
        "//perception/camera:colour_noise",
        "//perception/camera:depth_image",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//perception/camera:point_cloud",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "frame_directory_test",
    srcs = ["frame_directory_test.cc"],
    deps = [
        "//geometry:image_io",
        "//perception/camera:frame_directory",
    ],
)
