"""pb_cc_fuzzer: a libFuzzer target that is also a regression test.

    load("//tools/skylark:fuzz.bzl", "pb_cc_fuzzer")
    pb_cc_fuzzer(name = "plan_fuzzer", srcs = [...], deps = [...], corpus = glob(["corpus/plan/**"]))

Under --config=fuzz (clang, libFuzzer, ASan + UBSan) `name` links libFuzzer's main: run it
with tools/fuzz/run.sh. Otherwise it links //tools/fuzz:replay_main, and the test
`name + "_regression"` replays the corpus (seeds and every past finding) once.
"""

load("//tools/skylark:cc.bzl", "PB_COPTS")

def pb_cc_fuzzer(name, srcs, corpus, corpus_dirs, deps = [], copts = [], **kwargs):
    """corpus: the files (a glob); corpus_dirs: their directories, relative to the workspace."""
    native.cc_binary(
        name = name,
        testonly = True,
        srcs = srcs,
        copts = PB_COPTS + copts,
        deps = deps + select({
            "//tools/fuzz:fuzzing": [],
            "//conditions:default": ["//tools/fuzz:replay_main"],
        }),
        linkopts = select({
            "//tools/fuzz:fuzzing": ["-fsanitize=fuzzer"],
            "//conditions:default": [],
        }),
        **kwargs
    )
    native.sh_test(
        name = name + "_regression",
        size = "small",
        srcs = ["//tools/fuzz:replay_test.sh"],
        # -runs=0: under --config=fuzz the libFuzzer binary only replays the corpus too.
        args = ["$(location :%s)" % name, "-runs=0"] + corpus_dirs,
        data = [":" + name] + corpus,
    )
