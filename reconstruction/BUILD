# In-hand scanning's reconstruction (dissertation Sec. 4.3.2): item clouds from masked
# RGB-D views, SIFT + RANSAC and ICP registration, the pose graph, voxel fusion, Poisson
# surfaces, and the error of a reconstruction against its truth. OpenCV, PCL, Ceres and CGAL
# stay in the .cc files.
load("//tools/skylark:cc.bzl", "pb_cc_library")

package(default_visibility = ["//visibility:private"])

RECONSTRUCTION_USERS = [
    "//reconstruction:__subpackages__",
    "//tools:__subpackages__",
]

# The clouds and ICP that SwitchIt's panel localisation refines a tag pose with.
REGISTRATION_USERS = RECONSTRUCTION_USERS + ["//switchit/localization:__pkg__"]

pb_cc_library(
    name = "surface_cloud",
    srcs = ["surface_cloud.cc"],
    hdrs = ["surface_cloud.h"],
    copts = ["-O2"],
    visibility = REGISTRATION_USERS,
    deps = [
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "rigid_registration",
    srcs = ["rigid_registration.cc"],
    hdrs = ["rigid_registration.h"],
    visibility = REGISTRATION_USERS,
    deps = ["//third_party/eigen"],
)

pb_cc_library(
    name = "feature_registration",
    srcs = ["feature_registration.cc"],
    hdrs = ["feature_registration.h"],
    copts = ["-O2"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        ":rigid_registration",
        ":surface_cloud",
        "//geometry:image_io",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
        "//third_party/eigen",
        "//third_party/opencv:calib3d",
        "//third_party/opencv:features2d",
        "//third_party/opencv:imgproc",
        "//third_party/pcl:sample_consensus",
        "//third_party/pcl:registration",
    ],
)

pb_cc_library(
    name = "icp_registration",
    srcs = ["icp_registration.cc"],
    hdrs = ["icp_registration.h"],
    # Optimised in every build: PCL's templates are compiled here and tests run them.
    # GCC 12 at -O2 reports a false out-of-bounds SSE load inside PCL's Eigen code.
    copts = ["-O2", "-Wno-array-bounds"],
    visibility = REGISTRATION_USERS,
    deps = [
        ":rigid_registration",
        ":surface_cloud",
        "//third_party/eigen",
        "//third_party/pcl:features",
        "//third_party/pcl:filters",
        "//third_party/pcl:kdtree",
        "//third_party/pcl:registration",
    ],
)

pb_cc_library(
    name = "pose_graph",
    srcs = ["pose_graph.cc"],
    hdrs = ["pose_graph.h"],
    copts = ["-O2"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        "//third_party/ceres",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "voxel_fusion",
    srcs = ["voxel_fusion.cc"],
    hdrs = ["voxel_fusion.h"],
    copts = ["-O2"],
    visibility = RECONSTRUCTION_USERS,
    deps = [":surface_cloud"],
)

pb_cc_library(
    name = "poisson_surface",
    srcs = ["poisson_surface.cc"],
    hdrs = ["poisson_surface.h"],
    copts = ["-O2"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        ":surface_cloud",
        "//geometry:mesh",
        "//geometry:mesh_repair",
        "//third_party/pcl:surface",
    ],
)

pb_cc_library(
    name = "reconstruction_error",
    srcs = ["reconstruction_error.cc"],
    hdrs = ["reconstruction_error.h"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        "//geometry:mesh",
        "//geometry:point_mesh_distance",
        "//third_party/eigen",
    ],
)

pb_cc_library(
    name = "scan_pipeline",
    srcs = ["scan_pipeline.cc"],
    hdrs = ["scan_pipeline.h"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        ":feature_registration",
        ":icp_registration",
        ":poisson_surface",
        ":pose_graph",
        ":rigid_registration",
        ":surface_cloud",
        ":voxel_fusion",
        "//geometry:image_io",
        "//geometry:mesh",
        "//perception/camera:depth_image",
        "//perception/camera:pinhole_camera",
    ],
)

pb_cc_library(
    name = "recording_scan",
    srcs = ["recording_scan.cc"],
    hdrs = ["recording_scan.h"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        ":scan_pipeline",
        "//geometry:image_io",
        "//perception/backflow",
        "//perception/camera:frame_directory",
    ],
)

pb_cc_library(
    name = "model_study",
    srcs = ["model_study.cc"],
    hdrs = ["model_study.h"],
    visibility = RECONSTRUCTION_USERS,
    deps = [
        ":reconstruction_error",
        ":scan_pipeline",
        "//perception/backflow:baselines",
        "//perception/synthetic:inhand_sequence",
    ],
)
