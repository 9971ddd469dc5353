#include "complexity/channel.h"

#include <cmath>
#include <vector>

namespace entropic {

namespace {

std::vector<double> marginals(std::span<const JointEntry> joint, int cell_count) {
  std::vector<double> a(size_t(cell_count), 0.0);
  for (const JointEntry& e : joint) a[e.i] += e.p;
  return a;
}

double plogp(double p) { return p > 0 ? p * std::log2(p) : 0; }

// I_ij of eq. 2.93, which is p_ij log(p_ij / (a_i a_j)).
double information_of(const JointEntry& e, const std::vector<double>& a) {
  return e.p > 0 ? e.p * std::log2(e.p / (a[e.i] * a[e.j])) : 0;
}

}  // namespace

ChannelMeasures channel_measures(std::span<const JointEntry> joint, int cell_count) {
  std::vector<double> a = marginals(joint, cell_count);
  ChannelMeasures m;
  for (double ai : a) m.HP -= plogp(ai);
  for (const JointEntry& e : joint) {
    if (!(e.p > 0)) continue;
    double F = e.p / a[e.i];
    m.HS -= a[e.i] * plogp(F);
    m.HJ -= plogp(e.p);
    m.IS += information_of(e, a);
  }
  return m;
}

std::vector<JointEntry> pair_information(std::span<const JointEntry> joint, int cell_count) {
  std::vector<double> a = marginals(joint, cell_count);
  std::vector<JointEntry> I(joint.begin(), joint.end());
  for (JointEntry& e : I) e.p = information_of(e, a);
  return I;
}

}  // namespace entropic
