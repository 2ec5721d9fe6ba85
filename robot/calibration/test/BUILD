load("//tools/skylark:cc.bzl", "pb_cc_library", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

# A checkerboard held in front of a camera, drawn by ray casting onto its plane (4 samples
# per pixel): the images the detection and calibration tests read.
pb_cc_library(
    name = "board_views",
    testonly = True,
    srcs = ["board_views.cc"],
    hdrs = ["board_views.h"],
    deps = [
        "//geometry:image_io",
        "//perception/camera:pinhole_camera",
        "//robot/calibration:checkerboard",
        "//third_party/eigen",
    ],
)

pb_cc_test(
    name = "checkerboard_test",
    srcs = ["checkerboard_test.cc"],
    deps = [
        ":board_views",
        "//robot/calibration:checkerboard",
    ],
)

pb_cc_test(
    name = "hand_eye_test",
    srcs = ["hand_eye_test.cc"],
    deps = [
        ":board_views",
        "//robot/calibration:checkerboard",
        "//robot/calibration:hand_eye",
    ],
)

pb_cc_test(
    name = "box_footprint_test",
    srcs = ["box_footprint_test.cc"],
    deps = ["//robot/calibration:box_footprint"],
)
