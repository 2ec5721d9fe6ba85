# SwitchIt's benchmark protocols (Sec. 6.5), as libraries the bench binary calls.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "localization_study",
    srcs = ["localization_study.cc"],
    hdrs = ["localization_study.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//perception/camera:pinhole_camera",
        "//switchit/localization:panel_localizer",
        "//switchit/sim:rendered_panel",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "operation_study",
    srcs = ["operation_study.cc"],
    hdrs = ["operation_study.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//geometry:pose",
        "//perception/camera:pinhole_camera",
        "//switchit/localization:panel_localizer",
        "//switchit/model:button_survey",
        "//switchit/model:button_type",
        "//switchit/operation:panel_session",
        "//switchit/sim:demo_panel",
        "//switchit/sim:physical_panel",
        "//switchit/sim:simulated_camera",
        "//switchit/sim:spec_zones",
        "//switchit/state:two_halves",
        "//switchit/state:zone_sampling",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "push_accuracy_study",
    srcs = ["push_accuracy_study.cc"],
    hdrs = ["push_accuracy_study.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        "//perception/camera:pinhole_camera",
        "//switchit/arm:tip_calibration",
        "//switchit/localization:panel_localizer",
        "//switchit/sim:demo_panel",
        "//switchit/sim:physical_panel",
        "//switchit/sim:rendered_panel",
        "//third_party/eigen",
    ],
)
