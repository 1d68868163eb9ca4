// D Table 5.1, "Box Sizes Successfully Lifted": the nine boxes ALPHRED-2 picked up, as edge
// lengths length x width x height (D's header says cm^3; its entries are edge lengths in cm,
// here in m). Box 4 is D's nominal box (D 5.4). Used by `alphred report`'s manipulation table
// and the grasp tests.
#pragma once

#include <array>

namespace alphred::task {

struct Table51Box {
  int number;
  double length_m, width_m, height_m;
};

inline constexpr std::array<Table51Box, 9> kTable51 = {{{1, 0.48, 0.345, 0.175},
                                                        {2, 0.415, 0.33, 0.14},
                                                        {3, 0.39, 0.32, 0.27},
                                                        {4, 0.31, 0.215, 0.14},
                                                        {5, 0.26, 0.195, 0.14},
                                                        {6, 0.254, 0.178, 0.133},
                                                        {7, 0.23, 0.23, 0.10},
                                                        {8, 0.22, 0.21, 0.135},
                                                        {9, 0.16, 0.132, 0.11}}};

}  // namespace alphred::task
