// docksim video — median-cut palette. See palette.h.
#include "palette.h"

#include <algorithm>
#include <numeric>

namespace docksim::video_detail {
namespace {

constexpr int kBins = 32768;

int channel(int bin, int c) { return (bin >> (10 - 5 * c)) & 31; }

struct Box {
  std::vector<int> bins;  // non-empty bins
  std::uint64_t count = 0;
  int longest = 0;  // channel with the largest range
  int range = 0;    // that range [bins]
};

Box make_box(std::vector<int> bins, const std::vector<std::uint64_t>& hist) {
  Box b;
  b.bins = std::move(bins);
  int lo[3] = {31, 31, 31}, hi[3] = {0, 0, 0};
  for (int bin : b.bins) {
    b.count += hist[bin];
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], channel(bin, c));
      hi[c] = std::max(hi[c], channel(bin, c));
    }
  }
  for (int c = 0; c < 3; ++c)
    if (hi[c] - lo[c] > b.range) b.range = hi[c] - lo[c], b.longest = c;
  return b;
}

}  // namespace

Palette median_cut(const std::vector<const Image*>& images, int max_colours) {
  max_colours = std::clamp(max_colours, 1, 256);
  std::vector<std::uint64_t> hist(kBins, 0);
  for (const Image* im : images)
    for (std::size_t i = 0; i + 3 < im->rgba.size(); i += 4)
      ++hist[((im->rgba[i] >> 3) << 10) | ((im->rgba[i + 1] >> 3) << 5) | (im->rgba[i + 2] >> 3)];
  std::vector<int> used;
  for (int b = 0; b < kBins; ++b)
    if (hist[b]) used.push_back(b);
  if (used.empty()) used.push_back(0), hist[0] = 1;

  // Split the box with the largest count x range at the weighted median of its longest channel.
  std::vector<Box> boxes{make_box(used, hist)};
  while (int(boxes.size()) < max_colours) {
    std::size_t best = boxes.size();
    std::uint64_t best_score = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const std::uint64_t score = boxes[i].count * std::uint64_t(boxes[i].range);
      if (boxes[i].bins.size() > 1 && boxes[i].range > 0 && score > best_score) best = i, best_score = score;
    }
    if (best == boxes.size()) break;  // every box is one bin
    Box& b = boxes[best];
    const int c = b.longest;
    std::stable_sort(b.bins.begin(), b.bins.end(), [&](int x, int y) { return channel(x, c) < channel(y, c); });
    std::uint64_t acc = 0;
    std::size_t cut = 1;
    for (; cut < b.bins.size(); ++cut) {
      acc += hist[b.bins[cut - 1]];
      if (2 * acc >= b.count) break;
    }
    cut = std::clamp<std::size_t>(cut, 1, b.bins.size() - 1);
    std::vector<int> lo(b.bins.begin(), b.bins.begin() + std::ptrdiff_t(cut)), hi(b.bins.begin() + std::ptrdiff_t(cut), b.bins.end());
    b = make_box(std::move(lo), hist);
    boxes.push_back(make_box(std::move(hi), hist));
  }

  Palette p;
  for (const Box& b : boxes) {
    double sum[3] = {0, 0, 0};
    for (int bin : b.bins)
      for (int c = 0; c < 3; ++c) sum[c] += double(hist[bin]) * ((channel(bin, c) << 3) | 4);
    std::array<std::uint8_t, 3> rgb;
    for (int c = 0; c < 3; ++c) rgb[c] = std::uint8_t(std::clamp(sum[c] / double(b.count) + 0.5, 0.0, 255.0));
    p.colours.push_back(rgb);
  }
  p.nearest.resize(kBins);
  for (int bin = 0; bin < kBins; ++bin) {
    int best = 0, best_d = 1 << 30;
    for (std::size_t k = 0; k < p.colours.size(); ++k) {
      int d = 0;
      for (int c = 0; c < 3; ++c) {
        const int e = ((channel(bin, c) << 3) | 4) - p.colours[k][c];
        d += e * e;
      }
      if (d < best_d) best_d = d, best = int(k);
    }
    p.nearest[bin] = std::uint8_t(best);
  }
  return p;
}

}  // namespace docksim::video_detail
