// The test binaries' main: the same allocator set-up as the product's processes.
#include <gtest/gtest.h>

#include "policy/allocator.h"

int main(int argc, char** argv) {
  rdh::policy::KeepTensorMemoryInProcess();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
