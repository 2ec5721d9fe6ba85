load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

pb_cc_test(
    name = "panel_database_test",
    srcs = ["panel_database_test.cc"],
    deps = [
        "//switchit/panel:panel",
        "//switchit/panel:panel_database",
        "//third_party/nlohmann_json",
        "//third_party/sqlite",
    ],
)

pb_cc_test(
    name = "panel_json_test",
    srcs = ["panel_json_test.cc"],
    deps = ["//switchit/panel:panel_json"],
)
