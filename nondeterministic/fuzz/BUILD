# Fuzz targets of the certificate and policy parsers (tools/fuzz/run.sh runs them under
# --config=fuzz; here each is a regression test of its corpus).
load("//tools/skylark:fuzz.bzl", "pb_cc_fuzzer")

package(default_visibility = ["//visibility:private"])

pb_cc_fuzzer(
    name = "certificate_fuzzer",
    srcs = ["solution_fuzzer.cc"],
    copts = ["-DPB_FUZZ_PARSER=PB_CERTIFICATE"],
    corpus = glob(["corpus/certificate/**"]),
    corpus_dirs = ["nondeterministic/fuzz/corpus/certificate"],
    deps = [
        "//nondeterministic:certificate_io",
        "//nondeterministic:policy_io",
    ],
)

pb_cc_fuzzer(
    name = "policy_fuzzer",
    srcs = ["solution_fuzzer.cc"],
    copts = ["-DPB_FUZZ_PARSER=PB_POLICY"],
    corpus = glob(["corpus/policy/**"]),
    corpus_dirs = ["nondeterministic/fuzz/corpus/policy"],
    deps = [
        "//nondeterministic:certificate_io",
        "//nondeterministic:policy_io",
    ],
)
