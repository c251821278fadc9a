// Compare two solver settings over the default 55 x 65 grid (or the 11 x 13 grid with "coarse"):
//   build/bench/compare_settings [coarse] [ric] A:key=value... B:key=value...
// A and B start from data/configs/paper_example.json; "ric" keeps only cases where A ricochets.
// Prints outcome differences, the largest max-depth difference and RHS statistics.
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/common/config_reader.hpp"
#include "drft/common/units.hpp"
#include <cstdio>
#include <algorithm>
#include <map>
using namespace drft;
int main(int argc, char** argv){
  auto j = load_json_file(std::string(DRFT_SOURCE_DIR) + "/data/configs/paper_example.json");
  j["output"]["trajectory"]=false;
  Json ja=j, jb=j; int na=55, nf=65; bool only_ricochet=false;
  for(int i=1;i<argc;i++){ std::string s=argv[i]; if(s.rfind("A:",0)==0) apply_override(ja,s.substr(2)); else if(s.rfind("B:",0)==0) apply_override(jb,s.substr(2)); else if(s=="coarse"){na=11;nf=13;} else if(s=="ric") only_ricochet=true; }
  auto sa = read_impact_config(ja, std::string(DRFT_SOURCE_DIR) + "/data/configs"), sb=read_impact_config(jb, std::string(DRFT_SOURCE_DIR) + "/data/configs");
  ImpactSolver A(sa), B(sb);
  double maxrel=0, maxabs=0; int diff=0, n=0; std::vector<long> ra, rb; std::map<std::string,int> ca;
  for(int a=0;a<na;a++) for(int f=0;f<nf;f++){ LaunchSpec l=sa.launch; l.angle_rad=deg_to_rad(20+50.0*a/(na-1)); l.froude=3.553+f*(24.87-3.553)/(nf-1);
    auto r1=A.solve(l); if(only_ricochet && r1.outcome!=Outcome::Ricochet) continue; auto r2=B.solve(l); n++;
    ra.push_back(r1.stats.rhs_evals); rb.push_back(r2.stats.rhs_evals); ca[to_string(r1.outcome)]++;
    double e=std::fabs(r1.max_depth_over_radius-r2.max_depth_over_radius); maxabs=std::max(maxabs,e); maxrel=std::max(maxrel,e/r1.max_depth_over_radius); if(r1.outcome!=r2.outcome){ diff++; if(diff<=5) printf("  diff a=%.2f Fr=%.3f %s vs %s\n", 20+50.0*a/(na-1), l.froude, to_string(r1.outcome).c_str(), to_string(r2.outcome).c_str());} }
  std::sort(ra.begin(),ra.end()); std::sort(rb.begin(),rb.end());
  printf("cases %d: outcome diffs %d, max depth diff %.2e R (rel %.2e); rhs A median %ld max %ld; B median %ld max %ld\n", n, diff, maxabs, maxrel, ra[ra.size()/2], ra.back(), rb[rb.size()/2], rb.back());
  for(auto&kv:ca) printf("  A %s %d\n", kv.first.c_str(), kv.second);
}
