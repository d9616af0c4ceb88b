// The main of the test binaries that run networks: the allocator set-up of the product's network
// processes (policy/allocator.h).
#include <gtest/gtest.h>

#include "policy/allocator.h"

int main(int argc, char** argv) {
  rdh::policy::KeepTensorMemoryInProcess();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
