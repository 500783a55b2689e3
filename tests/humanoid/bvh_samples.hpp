// Small hand-written BVH files shared by the humanoid tests, with forward kinematics worked out
// by hand in the tests that use them, and a line-editing helper for building broken variants.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace mpyr::humanoid::test {

// A-B-C chain, standard CMU-like channel order (positions, then Z Y X rotations). 25 lines.
inline const char* const kChainBvh =
    "HIERARCHY\n"                                                                 // 1
    "ROOT A\n"                                                                    // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 0 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "  JOINT B\n"                                                                 // 6
    "  {\n"                                                                       // 7
    "    OFFSET 0 2 0\n"                                                          // 8
    "    CHANNELS 3 Zrotation Yrotation Xrotation\n"                              // 9
    "    JOINT C\n"                                                               // 10
    "    {\n"                                                                     // 11
    "      OFFSET 1 0 0\n"                                                        // 12
    "      CHANNELS 3 Zrotation Yrotation Xrotation\n"                            // 13
    "      End Site\n"                                                            // 14
    "      {\n"                                                                   // 15
    "        OFFSET 0 0 3\n"                                                      // 16
    "      }\n"                                                                   // 17
    "    }\n"                                                                     // 18
    "  }\n"                                                                       // 19
    "}\n"                                                                         // 20
    "MOTION\n"                                                                    // 21
    "Frames: 2\n"                                                                 // 22
    "Frame Time: 0.5\n"                                                           // 23
    "0 0 0 0 0 0 0 0 0 0 0 0\n"                                                   // 24
    "1 2 3 90 0 0 0 0 90 0 0 0\n";                                                // 25

// Interleaved, non-standard channels: the root has no Yposition (its OFFSET y is used), rotation
// order X Z Y; the child rotates Y then X. CRLF line ends, braces on the name line.
inline const char* const kOddOrderBvh =
    "HIERARCHY\r\n"
    "ROOT R {\r\n"
    "\tOFFSET 10 20 30\r\n"
    "\tCHANNELS 5 Xrotation Zposition Zrotation Xposition Yrotation\r\n"
    "\tJOINT T {\r\n"
    "\t\tOFFSET 1 0 0\r\n"
    "\t\tCHANNELS 2 Yrotation Xrotation\r\n"
    "\t\tEnd Site {\r\n"
    "\t\t\tOFFSET 0 1 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "}\r\n"
    "MOTION\r\n"
    "Frames: 2\r\n"
    "Frame Time: 0.0333333\r\n"
    "90 5 90 7 0 0 0\r\n"
    "90 5 90 7 0 90 90\r\n";

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// Replaces 1-based line `number` of `text` with `replacement` (which may hold several lines or
// none, to delete it).
inline std::string with_line(const std::string& text, int number, const std::string& replacement) {
  std::vector<std::string> lines = split_lines(text);
  std::string out;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    if (i + 1 == number) {
      if (!replacement.empty()) out += replacement + "\n";
    } else {
      out += lines[static_cast<std::size_t>(i)] + "\n";
    }
  }
  return out;
}

}  // namespace mpyr::humanoid::test
