// The chart of how the cost grows: bench/scaling.sh's table read with located errors, and
// drawn with one legend line per mode and run and decade ticks around the data.
#include <algorithm>
#include <fstream>

#include <catch2/catch.hpp>

#include "shadelab/error.h"
#include "shadelab/figures/figure.h"

namespace fs = std::filesystem;
using namespace shadelab;
using namespace shadelab::figures;

namespace {

const char* const kHeader =
    "sweep,scene,size,triangles,mode,threads,median_ms,peak_rss_mb,trace_bytes_per_pixel,rounds\n";

fs::path write(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "shadelab_scaling_plot_test";
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
}

// The table's header, then `rows`. (Appended, not `std::string(kHeader) + rows`: GCC 12 at
// -O2 warns, falsely, that the operator+ of a temporary writes out of bounds.)
std::string table(const char* rows) {
    std::string text = kHeader;
    text.append(rows);
    return text;
}

std::string error_of(const fs::path& csv) {
    try {
        read_scaling_csv(csv);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("figures: the scaling table is read with its sizes, and bad lines are named") {
    const fs::path csv =
        write("ok.csv", table("size,four_spheres,320x240,13440,phong,2,5.6,20.1,-,3\n"
                              "triangles,sphere_6,640x480,100,flat,traced,2.78,37,"
                              "23.1,3\n"));
    const std::vector<ScalingRow> rows = read_scaling_csv(csv);
    REQUIRE(rows.size() == 2);
    CHECK_FALSE(rows[0].over_triangles);
    CHECK(rows[0].pixels == 320.0 * 240.0);  // 76 800
    CHECK(rows[0].triangles == 13440);
    CHECK(rows[0].mode == "phong");
    CHECK(rows[0].threads == "2");
    CHECK(rows[0].median_ms == 5.6);
    CHECK(rows[1].over_triangles);
    CHECK(rows[1].threads == "traced");
    CHECK(rows[1].pixels == 640.0 * 480.0);

    using Catch::Contains;
    CHECK_THAT(error_of(write("head.csv", "a,b\n")),
               Contains("head.csv:1: not bench/scaling.sh's table"));
    CHECK_THAT(error_of(write("cells.csv", table("size,x,320x240,1,flat,1\n"))),
               Contains("cells.csv:2: expected 10 comma-separated cells, got 6"));
    CHECK_THAT(error_of(write("ms.csv", table("size,x,320x240,1,flat,1,nan,20,-,3\n"))),
               Contains("ms.csv:2: median_ms: expected a positive number up to 1e12, got \"nan\""));
    // A side of 1e200 pixels is refused: its decades would never end (the chart hung on it).
    CHECK_THAT(error_of(write("huge.csv", table("size,x,1e200x1e200,1,flat,1,5,20,-,3\n"))),
               Contains("huge.csv:2: width: expected a positive number up to 1e12, got \"1e200\""));
    CHECK_THAT(error_of(write("mode.csv", table("size,x,320x240,1,toon,1,5,20,-,3\n"))),
               Contains("mode.csv:2: mode: expected flat, gouraud or phong, got \"toon\""));
    CHECK_THAT(error_of(write("size.csv", table("size,x,320,1,flat,1,5,20,-,3\n"))),
               Contains("size.csv:2: size: expected WxH, got \"320\""));
    CHECK_THAT(error_of(write("empty.csv", kHeader)), Contains("empty.csv: the table has no rows"));
    CHECK_THAT(error_of(fs::temp_directory_path() / "shadelab_no_such_table.csv"),
               Contains("cannot open the scaling table file, expected an existing file"));
}

TEST_CASE("figures: the scaling chart has a legend line per mode and run and decade ticks") {
    // Two sizes, 76 800 and 8 294 400 pixels: the x axis spans the decades 10k to 10M; times
    // from 5.6 to 233 ms: the y axis spans 1 to 1000 ms.
    std::string text = kHeader;
    for (const char* mode : {"flat", "phong"})
        for (const char* run : {"1", "2", "traced"}) {
            text += std::string("size,four_spheres,320x240,13440,") + mode + "," + run +
                    ",5.6,20,-,3\n";
            text += std::string("size,four_spheres,3840x2160,13440,") + mode + "," + run +
                    ",233,160,-,3\n";
        }
    text += "triangles,sphere_6,640x480,100,flat,1,1.9,32,-,3\n";  // not in the size chart
    ScalingPlot p;
    p.csv = write("chart.csv", text);
    p.out = p.csv.parent_path() / "chart.svg";
    const Written w = plot_scaling(p);
    REQUIRE(w.files == std::vector<fs::path>{p.out});
    CHECK(fs::file_size(p.out) > 1000);
    auto has = [&](const std::string& t) {
        return std::find(w.texts.begin(), w.texts.end(), t) != w.texts.end();
    };
    for (const char* t : {"Flat, 1 thread", "Flat, 2 threads", "Flat, traced", "Phong, 1 thread",
                          "Phong, 2 threads", "Phong, traced", "10k", "100k", "1M", "10M", "1",
                          "10", "100", "1000"})
        CHECK(has(t));
    CHECK_FALSE(has("Gouraud, 1 thread"));
    CHECK_FALSE(has("1k"));     // below the data's first decade
    CHECK_FALSE(has("10000"));  // above 233 ms's decade

    p.language = Language::Japanese;
    p.over = ScalingAxis::Triangles;
    p.out = p.csv.parent_path() / "chart_ja.svg";
    const Written ja = plot_scaling(p);
    CHECK(std::find(ja.texts.begin(), ja.texts.end(), "フラット、1 スレッド") != ja.texts.end());
    CHECK(std::count_if(ja.texts.begin(), ja.texts.end(), [](const std::string& t) {
              return t.find("スレッド") != std::string::npos ||
                     t.find("トレース") != std::string::npos;
          }) == 1);  // the triangle sweep has one series
}
