load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "annotation_api_test",
    srcs = ["annotation_api_test.cc"],
    deps = [
        "//switchit/annotate:annotation_api",
        "//third_party/nlohmann_json",
    ],
)

