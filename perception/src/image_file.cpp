#include "airground/perception/image_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include <jpeglib.h>
#include <png.h>
#include <stb_image.h>
#include <tiffio.h>
#include <opencv2/imgcodecs.hpp>

#include "airground/core/input_file.h"

namespace airground::perception {
namespace {

/// Sends fd 2 to /dev/null for its lifetime.
class MutedStderr {
public:
  MutedStderr() : saved_(::dup(STDERR_FILENO)) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
  ~MutedStderr() {
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  MutedStderr(const MutedStderr&) = delete;
  MutedStderr& operator=(const MutedStderr&) = delete;

private:
  int saved_;
};

cv::Mat decodeGrey(const std::string& path) {
  try {
    return cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    return cv::Mat();
  }
}

/// The first bytes of a file, to tell its format by its signature.
std::string signature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char bytes[8] = {};
  in.read(bytes, sizeof bytes);
  return std::string(bytes, static_cast<std::size_t>(in.gcount()));
}

bool isTiff(const std::string& s) {
  return s.size() >= 4 && (s.compare(0, 4, std::string("II*\0", 4)) == 0 || s.compare(0, 4, std::string("MM\0*", 4)) == 0 ||
                           s.compare(0, 4, std::string("II+\0", 4)) == 0 || s.compare(0, 4, std::string("MM\0+", 4)) == 0);
}

bool isJpeg(const std::string& s) { return s.size() >= 3 && s.compare(0, 3, "\xFF\xD8\xFF") == 0; }

std::string formatName(const std::string& s) {
  if (s.rfind("\x89PNG", 0) == 0) return "PNG";
  if (isJpeg(s)) return "JPEG";
  if (s.rfind("BM", 0) == 0) return "BMP";
  if (s.rfind("GIF", 0) == 0) return "GIF";
  if (!s.empty() && s[0] == 'P') return "PNM";
  return "image";
}

/// libtiff reports through handlers; these keep its messages off stderr.
int quietTiffHandler(TIFF*, void*, const char*, const char*, va_list) { return 1; }

Result<ImageHeader> readTiffHeader(const std::string& path) {
  std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> options(TIFFOpenOptionsAlloc(), TIFFOpenOptionsFree);
  TIFFOpenOptionsSetErrorHandlerExtR(options.get(), quietTiffHandler, nullptr);
  TIFFOpenOptionsSetWarningHandlerExtR(options.get(), quietTiffHandler, nullptr);
  std::unique_ptr<TIFF, void (*)(TIFF*)> tiff(TIFFOpenExt(path.c_str(), "r", options.get()), TIFFClose);
  std::uint32_t width = 0, height = 0;
  if (!tiff || TIFFGetField(tiff.get(), TIFFTAG_IMAGEWIDTH, &width) != 1 ||
      TIFFGetField(tiff.get(), TIFFTAG_IMAGELENGTH, &height) != 1)
    return makeError(path + ": corrupt TIFF header");
  return ImageHeader{"TIFF", width, height};
}

/// libjpeg's error manager, made to keep its first warning and to jump back on an error
/// instead of printing and exiting (libjpeg's documented way, example.c).
struct JpegState {
  jpeg_decompress_struct cinfo{};
  jpeg_error_mgr manager{};
  std::jmp_buf jump{};
  char message[JMSG_LENGTH_MAX] = {};
  bool warned = false;
};

void jpegErrorExit(j_common_ptr cinfo) {
  auto* state = reinterpret_cast<JpegState*>(cinfo->client_data);
  (*cinfo->err->format_message)(cinfo, state->message);
  std::longjmp(state->jump, 1);
}

void jpegEmitMessage(j_common_ptr cinfo, int level) {
  auto* state = reinterpret_cast<JpegState*>(cinfo->client_data);
  if (level < 0 && !state->warned) {  // a warning: corrupt data, decoding went on
    (*cinfo->err->format_message)(cinfo, state->message);
    state->warned = true;
  }
}

void jpegOutputMessage(j_common_ptr) {}

/// Decodes a JPEG as grey with libjpeg (the library OpenCV decodes with, the same grey
/// conversion), failing on its warnings: a truncated JPEG otherwise decodes as half grey.
/// Returns an empty image for a CMYK JPEG, which libjpeg cannot convert to grey.
Result<vpImage<unsigned char>> decodeJpegGrey(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return makeError(path + ": cannot be opened");
  auto state = std::make_unique<JpegState>();
  vpImage<unsigned char> I;
  state->cinfo.err = jpeg_std_error(&state->manager);
  state->manager.error_exit = jpegErrorExit;
  state->manager.emit_message = jpegEmitMessage;
  state->manager.output_message = jpegOutputMessage;
  state->cinfo.client_data = state.get();
  if (setjmp(state->jump)) {
    jpeg_destroy_decompress(&state->cinfo);
    return makeError(path + ": corrupt JPEG (libjpeg: " + std::string(state->message) + ")");
  }
  jpeg_create_decompress(&state->cinfo);
  jpeg_stdio_src(&state->cinfo, file.get());
  jpeg_read_header(&state->cinfo, TRUE);
  if (state->cinfo.num_components == 4) {
    jpeg_destroy_decompress(&state->cinfo);
    return I;
  }
  state->cinfo.out_color_space = JCS_GRAYSCALE;
  jpeg_start_decompress(&state->cinfo);
  I.resize(state->cinfo.output_height, state->cinfo.output_width);
  while (state->cinfo.output_scanline < state->cinfo.output_height) {
    JSAMPROW row = I[state->cinfo.output_scanline];
    jpeg_read_scanlines(&state->cinfo, &row, 1);
  }
  jpeg_finish_decompress(&state->cinfo);
  jpeg_destroy_decompress(&state->cinfo);
  if (state->warned) return makeError(path + ": corrupt JPEG (libjpeg: " + std::string(state->message) + ")");
  return I;
}

/// libpng's state for one decode: its messages are kept, never printed ("libpng error: …",
/// "libpng warning: …" would be lines on stderr besides ours).
struct PngState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = {};
  ~PngState() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}  // decoding goes on, as OpenCV's does

/// Decodes a PNG as 8-bit grey with libpng and the transforms OpenCV's PNG decoder applies
/// for IMREAD_GRAYSCALE (16 bits stripped, alpha stripped, palette expanded, grey of 1-4 bits
/// expanded, RGB to grey with weights 0.299, 0.587), so the pixels are OpenCV's.
Result<vpImage<unsigned char>> decodePngGrey(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) return makeError(path + ": cannot be opened");
  auto state = std::make_unique<PngState>();
  vpImage<unsigned char> I;
  std::vector<png_bytep> rows;
  state->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state.get(), pngError, pngWarning);
  if (!state->png) return makeError(path + ": out of memory");
  state->info = png_create_info_struct(state->png);
  if (!state->info) return makeError(path + ": out of memory");
  if (setjmp(png_jmpbuf(state->png))) return makeError(path + ": corrupt PNG (libpng: " + std::string(state->message) + ")");
  png_init_io(state->png, file.get());
  png_read_info(state->png, state->info);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(state->png, state->info, &width, &height, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  if (bit_depth == 16) png_set_strip_16(state->png);
  png_set_strip_alpha(state->png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(state->png);
  if ((color_type & PNG_COLOR_MASK_COLOR) == 0 && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(state->png);
  png_set_rgb_to_gray(state->png, 1, 0.299, 0.587);
  png_set_interlace_handling(state->png);
  png_read_update_info(state->png, state->info);
  if (png_get_rowbytes(state->png, state->info) != width)
    return makeError(path + ": PNG that does not decode to 8-bit grey");
  I.resize(height, width);
  rows.resize(height);
  for (png_uint_32 r = 0; r < height; ++r) rows[r] = I[r];
  png_read_image(state->png, rows.data());
  png_read_end(state->png, nullptr);
  return I;
}

}  // namespace

Result<ImageHeader> readImageHeader(const std::string& path) {
  if (const Status ok = checkInputFile(path, kMaxImageFileBytes); !ok) return ok.error();
  const std::string head = signature(path);
  if (head.empty()) return makeError(path + ": empty image file");
  if (isTiff(head)) return readTiffHeader(path);
  int width = 0, height = 0, components = 0;
  if (stbi_info(path.c_str(), &width, &height, &components) != 1 || width <= 0 || height <= 0)
    return makeError(path + ": not a readable image (corrupt, or not PNG, JPEG, BMP, PGM/PPM or TIFF)");
  return ImageHeader{formatName(head), static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height)};
}

Status checkImageSize(const std::string& what, std::uint64_t width, std::uint64_t height, std::uint64_t max_pixels) {
  if (width == 0 || height == 0) return makeError(what + ": image of " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
  if (width > max_pixels || height > max_pixels || width * height > max_pixels)
    return makeError(what + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels, more than the limit of " + std::to_string(max_pixels) + " pixels");
  return okStatus();
}

Result<vpImage<unsigned char>> readGreyImage(const std::string& path, bool quiet_decoder) {
  const Result<ImageHeader> header = readImageHeader(path);
  if (!header) return header.error();
  if (const Status size = checkImageSize(path, header->width, header->height); !size) return size.error();
  if (header->format == "PNG") return decodePngGrey(path);
  if (header->format == "JPEG") {
    Result<vpImage<unsigned char>> jpeg = decodeJpegGrey(path);
    if (!jpeg || jpeg->getSize() > 0) return jpeg;
  }
  cv::Mat mat;
  if (quiet_decoder) {
    const MutedStderr mute;
    mat = decodeGrey(path);
  } else {
    mat = decodeGrey(path);
  }
  if (mat.empty()) return makeError(path + ": not a readable image (corrupt or unknown format)");
  vpImage<unsigned char> I(static_cast<unsigned>(mat.rows), static_cast<unsigned>(mat.cols));
  for (int r = 0; r < mat.rows; ++r) std::copy(mat.ptr<unsigned char>(r), mat.ptr<unsigned char>(r) + mat.cols, I[r]);
  return I;
}

}  // namespace airground::perception
