# Fuzz targets of the plan, item-library and container-catalog parsers (tools/fuzz/run.sh
# runs them under --config=fuzz; here each is a regression test of its corpus).
load("//tools/skylark:fuzz.bzl", "pb_cc_fuzzer")

package(default_visibility = ["//visibility:private"])

[pb_cc_fuzzer(
    name = "%s_fuzzer" % name,
    srcs = ["parsers_fuzzer.cc"],
    copts = ["-DPB_FUZZ_PARSER=" + macro],
    corpus = glob(["corpus/%s/**" % name]),
    corpus_dirs = ["packing/fuzz/corpus/" + name],
    deps = [
        "//packing:plan",
        "//packing/items:container_catalog",
        "//packing/items:item_library",
    ],
) for name, macro in [
    ("plan", "PB_PLAN"),
    ("items", "PB_ITEMS"),
    ("containers", "PB_CONTAINERS"),
]]
