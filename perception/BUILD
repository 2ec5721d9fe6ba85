# Cameras and vision for every chapter (see camera/, synthetic/). perception never depends on
# packing or robot; they depend on it.
