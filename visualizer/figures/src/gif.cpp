// Animated GIFs of step sequences with giflib: each frame quantised to its own 256-colour
// table, looping for ever (the NETSCAPE2.0 extension), encoded in memory and written through a
// temporary file and a rename.
#include <gif_lib.h>

#include <stdexcept>
#include <string>

#include "figures_internal.h"
#include "shadelab/formats/output_file.h"

namespace shadelab::figures {

namespace {

int append(GifFileType* gif, const GifByteType* data, int length) {
    static_cast<std::string*>(gif->UserData)
        ->append(reinterpret_cast<const char*>(data), std::size_t(length));
    return length;
}

void check(int status, GifFileType* gif, const char* what) {
    if (status != GIF_ERROR) return;
    const int code = gif ? gif->Error : 0;
    throw std::runtime_error(std::string("GIF ") + what + ": " +
                             (GifErrorString(code) ? GifErrorString(code) : "error"));
}

}  // namespace

void write_gif(const std::filesystem::path& out,
               const std::vector<std::vector<std::uint8_t>>& frames, int width, int height,
               int delay_cs) {
    std::string bytes;
    int error = 0;
    GifFileType* gif = EGifOpen(&bytes, append, &error);
    if (!gif) throw std::runtime_error(std::string("GIF open: ") + GifErrorString(error));
    struct Closer {
        GifFileType*& g;
        ~Closer() {
            int e = 0;
            if (g) EGifCloseFile(g, &e);
        }
    } closer{gif};
    EGifSetGifVersion(gif, true);
    check(EGifPutScreenDesc(gif, width, height, 8, 0, nullptr), gif, "screen");
    // Loop for ever: the NETSCAPE2.0 application extension.
    const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    const GifByteType loop[] = {1, 0, 0};
    check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), gif, "extension");
    check(EGifPutExtensionBlock(gif, sizeof netscape, netscape), gif, "extension");
    check(EGifPutExtensionBlock(gif, sizeof loop, loop), gif, "extension");
    check(EGifPutExtensionTrailer(gif), gif, "extension");
    const std::size_t n = std::size_t(width) * std::size_t(height);
    std::vector<GifByteType> r(n), g(n), b(n), index(n);
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const std::vector<std::uint8_t>& px = frames[f];
        for (std::size_t i = 0; i < n; ++i) {  // Cairo's RGB24: B, G, R, unused
            b[i] = px[4 * i];
            g[i] = px[4 * i + 1];
            r[i] = px[4 * i + 2];
        }
        int size = 256;
        GifColorType colours[256];
        check(GifQuantizeBuffer(unsigned(width), unsigned(height), &size, r.data(), g.data(),
                                b.data(), index.data(), colours),
              gif, "quantise");
        ColorMapObject* map = GifMakeMapObject(256, colours);
        // The last frame stays up longer, so a loop's end reads as an end.
        const int delay = f + 1 == frames.size() ? delay_cs * 4 : delay_cs;
        const GifByteType control[] = {0, GifByteType(delay & 0xFF), GifByteType(delay >> 8), 0};
        check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, sizeof control, control), gif,
              "frame delay");
        const int status = EGifPutImageDesc(gif, 0, 0, width, height, false, map);
        GifFreeMapObject(map);
        check(status, gif, "frame");
        for (int y = 0; y < height; ++y)
            check(EGifPutLine(gif, index.data() + std::size_t(y) * std::size_t(width), width), gif,
                  "line");
    }
    const int status = EGifCloseFile(gif, &error);
    gif = nullptr;
    if (status == GIF_ERROR)
        throw std::runtime_error(std::string("GIF close: ") + GifErrorString(error));
    formats::write_output_file(out, bytes);
}

}  // namespace shadelab::figures
