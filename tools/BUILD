# Command-line tools: the binaries users run. Nothing may depend on this package.
load("//tools/skylark:cc.bzl", "pb_cc_binary", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

exports_files(
    ["setup.sh"],
)

# Sample data used by the README commands and the tool tests.
exports_files(
    ["data/bowl.obj"],
    visibility = ["//tools:__subpackages__"],
)

pb_cc_library(
    name = "cli_util",
    srcs = ["cli_util.cc"],
    hdrs = ["cli_util.h"],
)

# The options, input loading and --verify / --arrivals runs shared by ndop and qop.
pb_cc_library(
    name = "nondeterministic_cli",
    srcs = ["nondeterministic_cli.cc"],
    hdrs = ["nondeterministic_cli.h"],
    deps = [
        "//geometry:atomic_file",
        ":cli_util",
        ":mesh_repair_cli",
        "//geometry:pose",
        "//nondeterministic:replay",
        "//nondeterministic:solver_settings",
        "//packing:pack_item",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "switchit",
    srcs = ["switchit.cc"],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        "//perception/camera:frame_directory",
        "//reconstruction:icp_registration",
        "//switchit/annotate:annotation_server",
        "//switchit/operation:panel_session",
        "//switchit/panel:panel_database",
        "//switchit/sim:simulated_cell",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "bench_switchit",
    srcs = ["bench_switchit.cc"],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        "//geometry:atomic_file",
        "//geometry:image_io",
        "//packing/benchmark:line_plot",
        "//reconstruction:icp_registration",
        "//switchit/benchmark:localization_study",
        "//switchit/benchmark:operation_study",
        "//switchit/benchmark:push_accuracy_study",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "bench_scanning",
    srcs = ["bench_scanning.cc"],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        "//reconstruction:icp_registration",
        "//reconstruction:model_study",
        ":cli_util",
        "//geometry:atomic_file",
        "//geometry:image_io",
        "//packing:pack_item",
        "//packing/benchmark:line_plot",
        "//packing/benchmark:parallel_for",
        "//packing/items:item_library",
        "//perception/backflow:segmentation_study",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:inhand_dataset",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "inhandgen",
    srcs = ["inhandgen.cc"],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        "//geometry:atomic_file",
        "//packing:pack_item",
        "//packing/benchmark:parallel_for",
        "//packing/items:item_library",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:inhand_dataset",
        "//perception/synthetic:inhand_recording",
        "//perception/synthetic:inhand_sequence",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "scan",
    srcs = ["scan.cc"],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        "//geometry:atomic_file",
        "//geometry:mesh_io",
        "//packing:pack_item",
        "//packing/benchmark:parallel_for",
        "//packing/items:item_library",
        "//perception/camera:pinhole_camera",
        "//perception/synthetic:inhand_dataset",
        "//perception/synthetic:inhand_recording",
        "//perception/synthetic:inhand_sequence",
        "//reconstruction:icp_registration",
        "//reconstruction:reconstruction_error",
        "//reconstruction:recording_scan",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "meshinfo",
    srcs = ["meshinfo.cc"],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        "//geometry:convex_hull",
        "//geometry:heightmap",
        "//geometry:length_unit",
        "//geometry:image_io",
        "//geometry:mass_properties",
        "//geometry:mesh",
        "//geometry:mesh_io",
        "//geometry:mesh_repair",
        "//geometry:pose",
        "//geometry:self_intersections",
        "//geometry:stable_poses",
        "//packing/execution:plan_execution",
        "//robot/sim:convex_decomposition",
        "//robot/sim:decomposition_fidelity",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "itemgen",
    srcs = ["itemgen.cc"],
    visibility = ["//tools:__subpackages__"],
    deps = [
        "//geometry:atomic_file",
        ":cli_util",
        "//packing/items:catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//packing/items:library_generator",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "pack",
    srcs = ["pack.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        "//geometry:atomic_file",
        ":physics_cli",
        ":execution_cli",
        ":cli_util",
        ":mesh_repair_cli",
        "//geometry:image_io",
        "//packing/execution:physics_verifier",
        "//packing:pack_item",
        "//packing:pile_heightmaps",
        "//packing:plan",
        "//packing:plan_checker",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//robot/kinematics:staubli_tx90",
        "//robot/kinematics:ur5e",
        "//third_party/cli11",
    ],
)

# The simulator options shared by simulate and bench_execution.
pb_cc_library(
    name = "execution_cli",
    srcs = ["execution_cli.cc"],
    hdrs = ["execution_cli.h"],
    deps = [
        ":cli_util",
        "//packing/execution:plan_execution",
        "//robot/sim:execution",
        "//third_party/cli11",
    ],
)

# The physics-check flags shared by pack and bench_execution.
pb_cc_library(
    name = "physics_cli",
    srcs = ["physics_cli.cc"],
    hdrs = ["physics_cli.h"],
    deps = [
        "//packing:planner",
        "//packing/execution:physics_verifier",
        "//third_party/cli11",
    ],
)

# --strict-meshes / --max-hole-m of the tools that load item meshes.
pb_cc_library(
    name = "mesh_repair_cli",
    srcs = ["mesh_repair_cli.cc"],
    hdrs = ["mesh_repair_cli.h"],
    deps = [
        "//geometry:mesh_repair",
        "//packing:pack_item",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "simulate",
    srcs = ["simulate.cc"],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        ":execution_cli",
        ":mesh_repair_cli",
        "//packing/cell:cell_strategy",
        "//packing/cell:sim_cell",
        "//packing/execution:plan_execution",
        "//geometry:atomic_file",
        "//geometry:image_io",
        "//packing:plan",
        "//robot/sim:execution",
        "//robot/sim:execution_report_json",
        "//third_party/cli11",
    ],
)

# Tables 2.1 / 2.2 and the small-order benchmark (a bench binary, not a test).
pb_cc_binary(
    name = "bench_offline",
    srcs = ["bench_offline.cc"],
    visibility = ["//tools:__subpackages__"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    deps = [
        "//packing/benchmark:parallel_for",
        ":cli_util",
        "//packing:pack_item",
        "//packing:plan_checker",
        "//packing/benchmark:independent_check",
        "//packing:planner",
        "//packing/gls",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//robot/kinematics:staubli_tx90",
        "//third_party/cli11",
    ],
)

# Which items a strict or a compliant vacuum cup can pack alone (a bench binary).
pb_cc_binary(
    name = "bench_grasps",
    srcs = ["bench_grasps.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":cli_util",
        "//packing:grasps",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//robot/kinematics:staubli_tx90",
        "//third_party/cli11",
    ],
)

# Table 2.3: plans sampled orders under both constraint levels and executes them.
pb_cc_binary(
    name = "bench_execution",
    srcs = ["bench_execution.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        "//geometry:atomic_file",
        ":physics_cli",
        ":cli_util",
        ":execution_cli",
        "//packing/execution:plan_execution",
        "//geometry:mesh_io",
        "//packing/benchmark:execution_protocol",
        "//packing/benchmark:independent_check",
        "//packing/execution:physics_verifier",
        "//packing:pack_item",
        "//packing:plan_checker",
        "//packing:plan",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//robot/kinematics:staubli_tx90",
        "//robot/sim:convex_decomposition",
        "//robot/sim:execution",
        "//third_party/cli11",
    ],
)

# NDOP certificates (Ch. 3, Alg. 6): compute, --verify every arrival order, --arrivals.
pb_cc_binary(
    name = "ndop",
    srcs = ["ndop.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":nondeterministic_cli",
        "//nondeterministic:certificate_io",
        "//nondeterministic:ndop",
        "//nondeterministic:replay",
        "//nondeterministic:solver_settings",
        "//third_party/cli11",
    ],
)

# QOP policy trees (Ch. 3, Algs. 7-8, 10, 12): compute, --verify every arrival order, --arrivals.
pb_cc_binary(
    name = "qop",
    srcs = ["qop.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        ":nondeterministic_cli",
        "//nondeterministic:policy_io",
        "//nondeterministic:qop",
        "//nondeterministic:replay",
        "//nondeterministic:solver_settings",
        "//third_party/cli11",
    ],
)

# Tables 3.1 / 3.2 and Figs. 3.15 / 3.16 (a bench binary, not a test; Fig. 3.14 is
# //nondeterministic/benchmark:ndop_artificial_bench).
pb_cc_binary(
    name = "bench_nondeterministic",
    srcs = ["bench_nondeterministic.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    deps = [
        "//packing/benchmark:parallel_for",
        ":cli_util",
        "//nondeterministic:ndop",
        "//nondeterministic:qop",
        "//nondeterministic:solver_settings",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//third_party/cli11",
    ],
)

# The Ch. 5 cell in simulation: V1-V4 under scaled grasp errors (Fig. 5.7, Table 5.2).
pb_cc_binary(
    name = "bench_robustness",
    srcs = ["bench_robustness.cc"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    visibility = ["//tools:__subpackages__"],
    deps = [
        "//geometry:atomic_file",
        "//packing/benchmark:parallel_for",
        "//packing/benchmark:robustness_study",
        ":cli_util",
        ":execution_cli",
        "//geometry:image_io",
        "//packing:pack_item",
        "//packing:planner",
        "//packing/benchmark:line_plot",
        "//packing/benchmark:robustness_protocol",
        "//packing/cell:sim_cell",
        "//packing/execution:plan_execution",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "bench_picking",
    srcs = ["bench_picking.cc"],
    visibility = ["//tools:__subpackages__"],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    deps = [
        ":cli_util",
        "//packing/items:item_library",
        "//perception/picking:picking_study",
        "//packing/cell:picking_library",
        "//perception/synthetic:picking_scene",
        "//third_party/cli11",
    ],
)

pb_cc_binary(
    name = "packcell",
    srcs = ["packcell.cc"],
    visibility = ["//tools:__subpackages__"],
    data = [
        "//tests/data:containers.json",
        "//tests/data:item_library",
        "//tests/data:items/items.json",
    ],
    deps = [
        "//packing/cell:driver_hardware",
        "//robot/drivers/epick:epick_gripper",
        "//robot/drivers/epick:fake_epick",
        "//robot/drivers/epick:modbus_rtu_link",
        "//robot/drivers/ur_rtde:fake_ur_controller",
        "//robot/drivers/ur_rtde:ur_arm",
        ":cli_util",
        "//packing:pack_item",
        "//packing/cell:cell_strategy",
        "//packing/cell:pack_cell",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
        "//packing/items:itemset_sampler",
        "//packing/cell:picking_library",
        "//third_party/cli11",
    ],
)
