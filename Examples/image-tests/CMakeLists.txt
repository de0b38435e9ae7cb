# A user's own image regression tests, against an installed Gratin:
#   cmake -S Examples/image-tests -B build-tests -DCMAKE_PREFIX_PATH=/where/gratin/is/installed
#   ctest --test-dir build-tests
# A failing test names its render and difference image in build-tests/gratin-image-tests/.
# After looking at a new render: GRATIN_PROMOTE_BASELINES=1 ctest --test-dir build-tests -R NAME
cmake_minimum_required(VERSION 3.25)
project(GratinImageTests NONE)
enable_testing()

find_package(Gratin 0.1 REQUIRED)

# The figure as it is.
gratin_add_image_test(NAME rings PIPELINE rings.gratin BASELINE baselines/rings.png SIZE 64x64)
# The same figure with a parameter changed: it must differ from the same baseline (the test
# that runs this project expects this one to fail, with its render and difference named).
gratin_add_image_test(NAME rings-changed PIPELINE rings.gratin BASELINE baselines/rings.png
                      SIZE 64x64 SET rings.frequency=13)
# Exact: the same pixels, at frame 0 (0 is a threshold and a frame, not "unset").
gratin_add_image_test(NAME rings-exact PIPELINE rings.gratin BASELINE baselines/rings.png
                      SIZE 64x64 FRAME 0 RMSE 0 MAX 0 MAX_OUTLIERS 0)
# Its own thresholds, and only the centre compared.
gratin_add_image_test(NAME rings-centre PIPELINE rings.gratin BASELINE baselines/rings.png
                      SIZE 64x64 RMSE 0.01 MAX 0.05 MEAN 0.01 MASK baselines/centre-mask.png)
