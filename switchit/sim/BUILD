# SwitchIt's simulated panels, as the camera sees them.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "rendered_panel",
    srcs = ["rendered_panel.cc"],
    hdrs = ["rendered_panel.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:mesh",
        "//geometry:primitives",
        "//perception/camera:colour_noise",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:depth_renderer",
        "//switchit/localization:tag_image",
        "//third_party/eigen",
    ],
)

# The panel's switches and the fingertip in the physics simulator (Bullet): what a primitive
# does to a switch, simulated.
pb_cc_library(
    name = "physical_panel",
    srcs = ["physical_panel.cc"],
    hdrs = ["physical_panel.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//geometry:pose",
        ":rendered_panel",
        "//geometry:primitives",
        "//robot/sim:bullet_eigen",
        "//switchit/arm:tip_calibration",
        "//switchit/model:button_type",
        "//switchit/model:force_stroke",
        "//switchit/primitives:arm_device",
        "//third_party/bullet",
        "//third_party/eigen",
    ],
)

# The arm's camera in the simulated world.
pb_cc_library(
    name = "simulated_camera",
    srcs = ["simulated_camera.cc"],
    hdrs = ["simulated_camera.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":physical_panel",
        ":rendered_panel",
        "//switchit/operation:rgbd_camera",
        "//third_party/eigen",
    ],
)

# The zones a user draws for a simulated switch.
pb_cc_library(
    name = "spec_zones",
    srcs = ["spec_zones.cc"],
    hdrs = ["spec_zones.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":physical_panel",
        "//switchit/operation:button_zones",
        "//switchit/panel",
    ],
)

# The four-switch panel of the operation study and `switchit --sim --demo`.
pb_cc_library(
    name = "demo_panel",
    srcs = ["demo_panel.cc"],
    hdrs = ["demo_panel.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":physical_panel",
        "//geometry:pose",
        "//perception/camera:pinhole_camera",
        "//switchit/arm:tip_calibration",
        "//third_party/eigen",
    ],
)

# SwitchIt's cell in simulation: what `switchit --sim` runs.
pb_cc_library(
    name = "simulated_cell",
    srcs = ["simulated_cell.cc"],
    hdrs = ["simulated_cell.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":demo_panel",
        ":physical_panel",
        ":simulated_camera",
        ":spec_zones",
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:frame_directory",
        "//perception/camera:pinhole_camera",
        "//switchit/panel",
        "//third_party/eigen",
    ],
)
