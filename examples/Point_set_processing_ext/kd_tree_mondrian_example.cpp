// Thesis §2.3: the cells of a 2D k-d tree (median split along the most spread dimension,
// Algorithm 1, i.e. CGAL's Median_of_max_spread) painted as a Mondrian-like picture.
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Splitters.h>

#include <png.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <random>

using K2 = CGAL::Simple_cartesian<double>;
using Traits = CGAL::Search_traits_2<K2>;
using Tree = CGAL::Kd_tree<Traits, CGAL::Median_of_max_spread<Traits>>;

namespace {

struct Canvas
{
  int width, height;
  std::vector<std::array<unsigned char, 3>> pixels;
  void fill(double x0, double y0, double x1, double y1, std::array<unsigned char, 3> color)
  {
    for(int y = std::max(0, int(y0)); y < std::min(height, int(y1)); ++y)
      for(int x = std::max(0, int(x0)); x < std::min(width, int(x1)); ++x)
        pixels[std::size_t(y) * width + x] = color;
  }
};

// Paints each leaf cell in a Mondrian palette (mostly white, some primaries), then the cutting
// lines in black, thicker near the root.
void paint(Tree::Node_const_handle node, double x0, double y0, double x1, double y1, int depth,
           std::mt19937& rng, Canvas& canvas)
{
  if(node->is_leaf()) {
    static const std::array<std::array<unsigned char, 3>, 5> palette{
      {{245, 245, 240}, {245, 245, 240}, {221, 1, 0}, {250, 201, 1}, {34, 80, 149}}};
    std::discrete_distribution<int> pick{6, 6, 1, 1, 1};
    canvas.fill(x0, y0, x1, y1, palette[pick(rng)]);
    return;
  }
  const auto* internal = static_cast<Tree::Internal_node_const_handle>(node);
  const int d = internal->cutting_dimension();
  const double c = internal->cutting_value();
  if(d == 0) {
    paint(internal->lower(), x0, y0, c, y1, depth + 1, rng, canvas);
    paint(internal->upper(), c, y0, x1, y1, depth + 1, rng, canvas);
  } else {
    paint(internal->lower(), x0, y0, x1, c, depth + 1, rng, canvas);
    paint(internal->upper(), x0, c, x1, y1, depth + 1, rng, canvas);
  }
  const double half = std::max(1.5, 6. - depth); // line half-width in pixels
  if(d == 0)
    canvas.fill(c - half, y0, c + half, y1, {20, 20, 20});
  else
    canvas.fill(x0, c - half, x1, c + half, {20, 20, 20});
}

bool write_png(const char* path, const Canvas& canvas)
{
  FILE* file = std::fopen(path, "wb");
  if(!file)
    return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, canvas.width, canvas.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for(int y = 0; y < canvas.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&canvas.pixels[std::size_t(y) * canvas.width][0]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(file) == 0;
}

} // namespace

int main(int argc, char** argv)
{
  const char* output = argc > 1 ? argv[1] : "mondrian.png";
  const int size = 600;
  // Few, well-spread points give large cells: a Poisson-disk sample with a large radius.
  const auto samples = CGAL::Point_set_processing_ext::poisson_disk_sample_rectangle(size, size, 110., 30, 3);
  std::vector<K2::Point_2> points;
  for(const auto& p : samples)
    points.emplace_back(p.x(), p.y());
  // Bucket size 1: one point per cell, as in Algorithm 1.
  Tree tree(points.begin(), points.end(), CGAL::Median_of_max_spread<Traits>(1));
  tree.build();
  Canvas canvas{size, size, std::vector<std::array<unsigned char, 3>>(size * size)};
  std::mt19937 rng(1921); // Tableau I
  paint(tree.root(), 0, 0, size, size, 0, rng, canvas);
  if(!write_png(output, canvas)) {
    std::cerr << "cannot write " << output << "\n";
    return 1;
  }
  std::cout << "wrote " << output << ": k-d tree of " << points.size() << " points\n";
  return 0;
}
