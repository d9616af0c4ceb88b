#pragma once
// CRC-32 (ISO-HDLC: the polynomial 0xEDB88320 reflected, as zlib, PNG and MCAP use): the check on
// the records of files the project appends to.
#include <cstddef>
#include <cstdint>

namespace rdh::nodes {

// The CRC of `size` bytes at `data`, continuing from `crc` (0 to start).
uint32_t Crc32(const void* data, size_t size, uint32_t crc = 0);

}  // namespace rdh::nodes
