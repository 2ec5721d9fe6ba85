# The npm packages of the browser tests (package.json, package-lock.json; installed into
# node_modules by tools/setup.sh with `npm ci`, never committed).
package(default_visibility = ["//visibility:private"])

filegroup(
    name = "node_modules",
    srcs = glob(["node_modules/**"]),
    visibility = ["//tools/test:__pkg__"],
)
