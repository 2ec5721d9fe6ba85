load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "two_halves_test",
    srcs = ["two_halves_test.cc"],
    deps = ["//switchit/state:two_halves"],
)

pb_cc_test(
    name = "zone_sampling_test",
    srcs = ["zone_sampling_test.cc"],
    deps = ["//switchit/state:zone_sampling"],
)
