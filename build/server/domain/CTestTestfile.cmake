# CMake generated Testfile for 
# Source directory: /work/main/server/domain
# Build directory: /work/main/build/server/domain
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
