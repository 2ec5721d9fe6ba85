load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "localization_study_test",
    srcs = ["localization_study_test.cc"],
    deps = ["//switchit/benchmark:localization_study"],
)

pb_cc_test(
    name = "operation_study_test",
    size = "medium",
    srcs = ["operation_study_test.cc"],
    deps = ["//switchit/benchmark:operation_study"],
)

pb_cc_test(
    name = "push_accuracy_study_test",
    size = "medium",
    srcs = ["push_accuracy_study_test.cc"],
    deps = ["//switchit/benchmark:push_accuracy_study"],
)
