# SwitchIt's panels (Sec. 6.4.3): the panel model and the SQLite panel database.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

pb_cc_library(
    name = "panel",
    srcs = ["panel.cc"],
    hdrs = ["panel.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = ["//switchit/model:button_type"],
)

pb_cc_library(
    name = "panel_json",
    srcs = ["panel_json.cc"],
    hdrs = ["panel_json.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":panel",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "panel_database",
    srcs = ["panel_database.cc"],
    hdrs = ["panel_database.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":panel",
        ":panel_json",
        "//third_party/nlohmann_json",
        "//third_party/sqlite",
    ],
)
