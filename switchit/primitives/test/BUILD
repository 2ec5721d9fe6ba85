load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "executor_test",
    srcs = ["executor_test.cc"],
    deps = [
        "//switchit/primitives:executor",
        "//switchit/primitives:primitives",
        "//switchit/primitives:simulated_arm",
    ],
)
