# The robust packing cell of Ch. 5: the placement error model, what the overhead camera tells
# the cell (sensed heightmap, deviation and protrusion detectors), the push maneuver. The
# executive (V1-V4) sits on these and on a Robot/Gripper/Camera interface that the simulator
# or the drivers implement.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

CELL_USERS = [
    "//packing:__subpackages__",
    "//tools:__subpackages__",
]

pb_cc_library(
    name = "place_error",
    srcs = ["place_error.cc"],
    hdrs = ["place_error.h"],
    visibility = CELL_USERS,
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "sensed_heightmap",
    srcs = ["sensed_heightmap.cc"],
    hdrs = ["sensed_heightmap.h"],
    visibility = CELL_USERS,
    deps = [
        "//geometry:heightmap",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "deviation",
    srcs = ["deviation.cc"],
    hdrs = ["deviation.h"],
    visibility = CELL_USERS,
    deps = [
        "//geometry:heightmap",
        "//geometry:mesh",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "protrusion",
    srcs = ["protrusion.cc"],
    hdrs = ["protrusion.h"],
    visibility = CELL_USERS,
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "overhead_camera",
    srcs = ["overhead_camera.cc"],
    hdrs = ["overhead_camera.h"],
    visibility = CELL_USERS,
    deps = [
        ":sensed_heightmap",
        "//geometry:mesh",
        "//geometry:primitives",
        "//perception/camera:depth_noise",
        "//perception/camera:pinhole_camera",
        "//perception/camera:point_cloud",
        "//perception/synthetic:depth_renderer",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "cell_strategy",
    srcs = ["cell_strategy.cc"],
    hdrs = ["cell_strategy.h"],
    visibility = CELL_USERS,
)

pb_cc_library(
    name = "sim_cell",
    srcs = ["sim_cell.cc"],
    hdrs = ["sim_cell.h"],
    visibility = CELL_USERS,
    deps = [
        ":cell_strategy",
        ":deviation",
        ":overhead_camera",
        ":place_error",
        ":protrusion",
        "//packing:pack_item",
        "//packing:planner",
        "//packing:sensed_obstacle",
        "//packing/execution:plan_execution",
        "//packing/items:container_catalog",
        "//robot/kinematics:staubli_tx90",
        "//robot/sim:execution",
        "//third_party/eigen",
    ],
)

# `packcell --sim`: perception, transfer planning and the simulated cell per order, with a
# journal.
pb_cc_library(
    name = "pack_cell",
    srcs = ["pack_cell.cc"],
    hdrs = ["pack_cell.h"],
    visibility = CELL_USERS,
    deps = [
        ":cell_hardware",
        ":sim_cell",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//perception/picking:item_identifier",
        "//perception/picking:picking_perception",
        "//perception/picking:picking_study",
        "//perception/picking:pose_estimator",
        "//perception/synthetic:picking_scene",
        "//robot/kinematics:ur5e",
        "//robot/motion:cell_scene",
        "//robot/motion:transfer_planner",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "cell_hardware",
    hdrs = ["cell_hardware.h"],
    visibility = CELL_USERS,
    deps = ["//robot/kinematics:arm_kinematics"],
)

# The cell's arm and gripper through the UR and EPick drivers.
pb_cc_library(
    name = "driver_hardware",
    srcs = ["driver_hardware.cc"],
    hdrs = ["driver_hardware.h"],
    visibility = CELL_USERS,
    deps = [
        ":cell_hardware",
        "//robot/drivers/epick:epick_gripper",
        "//robot/drivers/ur_rtde:ur_arm",
    ],
)

pb_cc_library(
    name = "picking_library",
    srcs = ["picking_library.cc"],
    hdrs = ["picking_library.h"],
    visibility = CELL_USERS,
    deps = [
        "//packing:pack_item",
        "//packing/items:item_library",
        "//perception/synthetic:inhand_dataset",
        "//perception/synthetic:picking_scene",
    ],
)
