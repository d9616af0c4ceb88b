// png_probe FILE X Y [X Y ...]: prints "X Y R G B" for each pixel (for the rendering test, which
// checks a browser's screenshot of an SVG at the places the episode put its entities).
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 4 || argc % 2 != 0) {
    std::fprintf(stderr, "usage: png_probe FILE X Y [X Y ...]\n");
    return 2;
  }
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, argv[1])) {
    std::fprintf(stderr, "png_probe: %s: %s\n", argv[1], image.message);
    return 1;
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    std::fprintf(stderr, "png_probe: %s: %s\n", argv[1], image.message);
    return 1;
  }
  for (int a = 2; a + 1 < argc; a += 2) {
    const long x = std::strtol(argv[a], nullptr, 10), y = std::strtol(argv[a + 1], nullptr, 10);
    if (x < 0 || y < 0 || x >= static_cast<long>(image.width) ||
        y >= static_cast<long>(image.height)) {
      std::fprintf(stderr, "png_probe: (%ld, %ld) outside the %ux%u image\n", x, y, image.width,
                   image.height);
      return 1;
    }
    const png_byte* p =
        &pixels[3 * (static_cast<size_t>(y) * image.width + static_cast<size_t>(x))];
    std::printf("%ld %ld %d %d %d\n", x, y, p[0], p[1], p[2]);
  }
  return 0;
}
