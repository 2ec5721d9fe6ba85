# SwitchIt's annotation page (Sec. 6.4.3, Fig. 6.6): a local web page on which a user draws
# each button's calibration zones on a panel's reference image and saves them to the panel
# database.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

# The page, compiled into the binary (no files to install beside it).
genrule(
    name = "annotation_page_cc",
    srcs = ["web/annotate.html"],
    outs = ["annotation_page.cc"],
    cmd = "(echo '#include \"switchit/annotate/annotation_api.h\"'; " +
          "echo 'namespace packbot::switchit {'; " +
          "echo 'const std::string& AnnotationPageHtml() { static const std::string page = R\"PAGE('; " +
          "cat $<; echo ')PAGE\"; return page; }'; echo '}') > $@",
)

pb_cc_library(
    name = "annotation_api",
    srcs = [
        "annotation_api.cc",
        ":annotation_page_cc",
    ],
    hdrs = ["annotation_api.h"],
    visibility = ["//switchit:__subpackages__"],
    deps = [
        "//switchit/panel:panel_database",
        "//switchit/panel:panel_json",
        "//third_party/nlohmann_json",
    ],
)

pb_cc_library(
    name = "annotation_server",
    srcs = ["annotation_server.cc"],
    hdrs = ["annotation_server.h"],
    visibility = [
        "//switchit:__subpackages__",
        "//tools:__subpackages__",
    ],
    deps = [
        ":annotation_api",
        "//switchit/panel:panel_database",
        "//third_party/httplib",
    ],
)
