load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "button_type_test",
    srcs = ["button_type_test.cc"],
    deps = ["//switchit/model:button_type"],
)

pb_cc_test(
    name = "force_stroke_test",
    srcs = ["force_stroke_test.cc"],
    deps = ["//switchit/model:force_stroke"],
)

pb_cc_test(
    name = "button_survey_test",
    srcs = ["button_survey_test.cc"],
    deps = ["//switchit/model:button_survey"],
)
