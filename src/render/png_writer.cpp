#include "render/png_writer.hpp"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "render/render_error.hpp"
#include "util/atomic_file.hpp"

// Choice of compression level and filter, by measurement on two 1280 x 720
// frames of the renderer (4x MSAA; a ~1000-triangle muscle, two props, 56
// arrows and a wireframe over the shadowed ground): "wide", the whole muscle
// in view, and "close", the muscle filling the middle of the image. Encode
// time is the better of two medians of 9 runs on the shared 2-core build
// machine (Debian 12, libpng 1.6.39, zlib 1.2.13):
//
//   level  filter  zlib strategy          wide: KiB     ms   close: KiB     ms
//   1      none    default                    110.2    9.0        196.1   11.6
//   2      none    default                    107.4    5.5        187.7    9.5   <- chosen
//   3      none    default                    104.9    6.0        182.2    9.6
//   6      none    default                     81.7   11.6        137.2   18.4
//   1      sub     default (= filtered)       121.7    7.7        217.8   12.2
//   2      sub     default (= filtered)       116.9    7.5        203.5   10.9
//   3      sub     default (= filtered)       109.1    8.0        182.4   16.0
//   2      sub     rle                        108.1    6.8        194.4   10.8
//   2      paeth   rle                         94.2    9.9        147.9   14.8
//   2      all     default (= filtered)       114.9   18.2        182.8   27.9
//   6      all     default (= filtered)        85.0   38.0        136.6   48.7
//
// The frames are mostly flat background and smooth shading, whose repeats
// zlib's matcher finds without a filter, so filtering costs time and, at these
// levels, even size. Level 2 without a filter is the fastest in both frames;
// FrameWriter runs it beside the renderer. Paeth with Z_RLE would save 12-21 %
// of the bytes at 1.5-1.8 times the encode time.

namespace myofem::render {

namespace {

// libpng reports errors by longjmp: everything that can longjmp runs inside
// encode_rows, which has no locals with destructors, and whose caller turns
// the failure into an exception once libpng's frames are gone

// state shared with libpng's callbacks: trivially destructible only
struct EncodeState {
  std::vector<std::uint8_t>* output;  // not owned
  bool out_of_memory;
  char message[256];
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<EncodeState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message != nullptr ? message : "unknown error");
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

void on_png_write(png_structp png, png_bytep data, png_size_t length) {
  auto* state = static_cast<EncodeState*>(png_get_io_ptr(png));
  try {
    state->output->insert(state->output->end(), data, data + length);
  } catch (...) {
    state->out_of_memory = true;
  }
  // png_error longjmps: only outside the catch block, where no C++ object is live
  if (state->out_of_memory) png_error(png, "out of memory");
}

void on_png_flush(png_structp) {}

int filter_flags(PngFilter filter) {
  switch (filter) {
    case PngFilter::none: return PNG_FILTER_NONE;
    case PngFilter::sub: return PNG_FILTER_SUB;
    case PngFilter::up: return PNG_FILTER_UP;
    case PngFilter::paeth: return PNG_FILTER_PAETH;
    case PngFilter::all: return PNG_ALL_FILTERS;
  }
  return PNG_FILTER_NONE;
}

// returns false when libpng failed (the message is in the error state)
bool encode_rows(png_structp png, png_infop info, const RgbImage* image, int compression_level, int filters) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image->width), static_cast<png_uint_32>(image->height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, compression_level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filters);
  png_write_info(png, info);
  for (int row = 0; row < image->height; ++row) {
    png_write_row(png, image->pixels.data() + 3 * static_cast<std::size_t>(row) * image->width);
  }
  png_write_end(png, info);
  return true;
}

// owner of libpng's write and info structures
class PngWriteStruct {
 public:
  explicit PngWriteStruct(EncodeState* state)
      : m_png(png_create_write_struct(PNG_LIBPNG_VER_STRING, state, on_png_error, on_png_warning)) {
    if (m_png == nullptr) throw RenderError("libpng: png_create_write_struct failed");
    m_info = png_create_info_struct(m_png);
    if (m_info == nullptr) {
      png_destroy_write_struct(&m_png, nullptr);
      throw RenderError("libpng: png_create_info_struct failed");
    }
    png_set_write_fn(m_png, state, on_png_write, on_png_flush);
  }
  ~PngWriteStruct() { png_destroy_write_struct(&m_png, &m_info); }
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;

  png_structp png() const { return m_png; }
  png_infop info() const { return m_info; }

 private:
  png_structp m_png = nullptr;
  png_infop m_info = nullptr;
};

}  // namespace

std::vector<std::uint8_t> encode_png(const RgbImage& image, const PngOptions& options) {
  if (!image.is_valid()) {
    throw std::invalid_argument("encode_png: image of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " with " + std::to_string(image.pixels.size()) +
                                " bytes");
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    throw std::invalid_argument("encode_png: compression level must be in 0..9");
  }
  std::vector<std::uint8_t> output;
  output.reserve(image.pixels.size() / 2);
  EncodeState state{&output, false, {}};
  const PngWriteStruct writer(&state);
  if (!encode_rows(writer.png(), writer.info(), &image, options.compression_level, filter_flags(options.filter))) {
    throw RenderError(std::string("libpng: ") + state.message);
  }
  return output;
}

void write_png(const RgbImage& image, const std::string& path, const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_png(image, options);
  write_file_atomically(path, [&bytes](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace myofem::render
