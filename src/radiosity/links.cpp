#include "radiosity/links.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace entropic {

void sort_links(std::vector<Link>& links) {
  std::sort(links.begin(), links.end(), [](const Link& a, const Link& b) {
    return a.receiver != b.receiver ? a.receiver < b.receiver : a.source < b.source;
  });
}

void gather(const std::vector<Link>& links, Hierarchy& hierarchy) {
  std::vector<size_t> starts;  // where each receiver's links begin
  for (size_t i = 0; i < links.size(); ++i)
    if (i == 0 || links[i].receiver != links[i - 1].receiver) starts.push_back(i);
  starts.push_back(links.size());
  tbb::parallel_for(size_t(0), starts.size() - 1, [&](size_t r) {
    RGB sum(0);
    for (size_t i = starts[r]; i < starts[r + 1]; ++i)
      sum += hierarchy.radiosity(links[i].source) * links[i].F;
    NodeRef receiver = links[starts[r]].receiver;
    hierarchy.received(receiver) += sum * float(hierarchy.area(receiver));
  });
}

}  // namespace entropic
