load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "execution_protocol_test",
    srcs = ["execution_protocol_test.cc"],
    deps = ["//packing/benchmark:execution_protocol"],
)

pb_cc_test(
    name = "independent_check_test",
    srcs = ["independent_check_test.cc"],
    deps = [
        "//geometry:primitives",
        "//packing:grasps",
        "//packing:pack_item",
        "//packing:plan",
        "//packing/benchmark:independent_check",
        "//robot/kinematics:staubli_tx90",
    ],
)

pb_cc_test(
    name = "robustness_protocol_test",
    srcs = ["robustness_protocol_test.cc"],
    deps = ["//packing/benchmark:robustness_protocol"],
)

pb_cc_test(
    name = "line_plot_test",
    srcs = ["line_plot_test.cc"],
    deps = ["//packing/benchmark:line_plot"],
)

pb_cc_test(
    name = "robustness_study_test",
    size = "medium",
    srcs = ["robustness_study_test.cc"],
    deps = [
        "//geometry:primitives",
        "//packing:pack_item",
        "//packing/benchmark:parallel_for",
        "//packing/benchmark:robustness_study",
    ],
)
