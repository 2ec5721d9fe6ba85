# SwitchIt (dissertation Ch. 6): the button model and taxonomy.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

SWITCHIT_USERS = [
    "//switchit:__subpackages__",
    "//tools:__subpackages__",
]

# The six button types and three operations (Sec. 6.3.1-6.3.2).
pb_cc_library(
    name = "button_type",
    srcs = ["button_type.cc"],
    hdrs = ["button_type.h"],
    visibility = SWITCHIT_USERS,
)

# The force-stroke characteristic of a switch (Sec. 6.3.4).
pb_cc_library(
    name = "force_stroke",
    srcs = ["force_stroke.cc"],
    hdrs = ["force_stroke.h"],
    visibility = SWITCHIT_USERS,
)

# Table 6.1 and the seeded campaign sampler.
pb_cc_library(
    name = "button_survey",
    srcs = ["button_survey.cc"],
    hdrs = ["button_survey.h"],
    visibility = SWITCHIT_USERS,
    deps = [
        ":button_type",
        ":force_stroke",
    ],
)
