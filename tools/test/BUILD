# End-to-end tests of the command-line tools.
load("//tools/skylark:cc.bzl", "pb_cc_test")

package(default_visibility = ["//visibility:private"])

sh_test(
    name = "meshinfo_cli_test",
    size = "medium",
    srcs = ["meshinfo_cli_test.sh"],
    args = [
        "$(location //tools:meshinfo)",
        "$(location //tools:data/bowl.obj)",
        "geometry/test/data/bad",
    ],
    data = [
        "//geometry/test:bad_meshes",
        "//tools:data/bowl.obj",
        "//tools:meshinfo",
    ],
)

sh_test(
    name = "itemgen_regenerate_test",
    size = "medium",
    srcs = ["itemgen_regenerate_test.sh"],
    args = [
        "$(location //tools:itemgen)",
        "$(location //tests/data:items/items.json)",
    ],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
        "//tools:itemgen",
    ],
)

sh_test(
    name = "itemgen_cli_test",
    size = "small",
    srcs = ["itemgen_cli_test.sh"],
    args = [
        "$(location //tools:itemgen)",
        "$(location //tests/data:items/items.json)",
    ],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
        "//tools:itemgen",
    ],
)

sh_test(
    name = "pack_cli_test",
    size = "medium",
    srcs = ["pack_cli_test.sh"],
    args = ["$(location //tools:pack)"],
    data = ["//tools:pack"],
)

sh_test(
    name = "bench_cli_test",
    size = "small",
    srcs = ["bench_cli_test.sh"],
    args = [
        "$(location //tools:bench_execution)",
        "$(location //tools:bench_grasps)",
        "$(location //tools:bench_offline)",
        "$(location //tools:bench_robustness)",
    ],
    data = [
        "cli_expect.sh",
        "//tools:bench_execution",
        "//tools:bench_grasps",
        "//tools:bench_offline",
        "//tools:bench_robustness",
    ],
)

sh_test(
    name = "simulate_cli_test",
    size = "medium",
    srcs = ["simulate_cli_test.sh"],
    args = [
        "$(location //tools:pack)",
        "$(location //tools:simulate)",
    ],
    data = [
        "//tools:pack",
        "//tools:simulate",
    ],
)

sh_test(
    name = "nondeterministic_cli_test",
    size = "medium",
    srcs = ["nondeterministic_cli_test.sh"],
    args = [
        "$(location //tools:ndop)",
        "$(location //tools:qop)",
    ],
    data = [
        "//tools:ndop",
        "//tools:qop",
    ],
)

sh_test(
    name = "bad_input_cli_test",
    size = "medium",
    srcs = ["bad_input_cli_test.sh"],
    args = [
        "$(location //tools:pack)",
        "$(location //tools:simulate)",
        "$(location //tools:meshinfo)",
        "$(location //tools:ndop)",
        "$(location //tools:qop)",
        "$(location //tools:itemgen)",
        "$(location //tools:bench_execution)",
        "$(location //tools:bench_offline)",
    ],
    data = [
        "//tests/data:item_library",
        "//tests/data:items/items.json",
        "//tools:bench_execution",
        "//tools:bench_offline",
        "//tools:itemgen",
        "//tools:meshinfo",
        "//tools:ndop",
        "//tools:pack",
        "//tools:qop",
        "//tools:simulate",
    ],
)

sh_test(
    name = "inhandgen_cli_test",
    size = "medium",
    srcs = ["inhandgen_cli_test.sh"],
    args = ["$(location //tools:inhandgen)"],
    data = ["//tools:inhandgen"],
)

sh_test(
    name = "bench_scanning_cli_test",
    size = "medium",
    srcs = ["bench_scanning_cli_test.sh"],
    args = ["$(location //tools:bench_scanning)"],
    data = [
        "cli_expect.sh",
        "//tools:bench_scanning",
    ],
)

# The SwitchIt annotation page in headless Chromium (Debian's), driven by playwright-core
# from npm (tools/web).
sh_test(
    name = "annotate_page_test",
    size = "medium",
    srcs = ["annotate_page_test.sh"],
    args = [
        "$(location //tools:switchit)",
        "$(location annotate_page_test.cjs)",
        "tools/web/node_modules",
    ],
    data = [
        "annotate_page_test.cjs",
        "//tools:switchit",
        "//tools/web:node_modules",
    ],
)

sh_test(
    name = "switchit_cli_test",
    size = "large",
    srcs = ["switchit_cli_test.sh"],
    args = ["$(location //tools:switchit)"],
    data = [
        "cli_expect.sh",
        "//tools:switchit",
    ],
)

sh_test(
    name = "bench_switchit_cli_test",
    size = "medium",
    srcs = ["bench_switchit_cli_test.sh"],
    args = ["$(location //tools:bench_switchit)"],
    data = [
        "cli_expect.sh",
        "//tools:bench_switchit",
    ],
)

sh_test(
    name = "scan_cli_test",
    size = "large",
    srcs = ["scan_cli_test.sh"],
    args = [
        "$(location //tools:scan)",
        "$(location //tools:meshinfo)",
    ],
    data = [
        "//tools:meshinfo",
        "//tools:scan",
    ],
)

sh_test(
    name = "packcell_cli_test",
    size = "large",
    srcs = ["packcell_cli_test.sh"],
    args = ["$(location //tools:packcell)"],
    data = [
        "cli_expect.sh",
        "//tools:packcell",
    ],
)
