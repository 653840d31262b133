// Every BVH error class: the hand-made files of tests/error_corpus (one per class, positions listed in
// its README.md) and in-memory variants, each asserting the ParseError kind and where it points.
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/bvh.hpp"
#include "io/parse_error.hpp"

namespace {

using mocapkf::io::ParseError;
using Kind = ParseError::Kind;

const std::filesystem::path kBad = std::filesystem::path(MOCAPKF_ERROR_CORPUS);

// The valid text every bad file and in-memory case is a variant of (lines 1..21).
const std::string kGood =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "\tOFFSET 0 0 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT Chest\n"
    "\t{\n"
    "\t\tOFFSET 0 5 0\n"
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 4 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 3\n"
    "Frame Time: 0.033333\n"
    "0.0000 90.0000 0.0000 0.0000 0.0000 0.0000 1.0000 2.0000 3.0000\n"
    "1.0000 90.0000 0.0000 5.0000 0.0000 0.0000 2.0000 3.0000 4.0000\n"
    "2.0000 90.0000 0.0000 10.0000 0.0000 0.0000 3.0000 4.0000 5.0000\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct Failure {
  Kind kind;
  int line;
  int column;
  std::string message;
};

Failure parse_failure(const std::string& text) {
  try {
    mocapkf::io::parse_bvh(text, "mem.bvh");
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "mem.bvh");
    return {e.kind(), e.line(), e.column(), e.what()};
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return {Kind::UnknownFormat, -1, -1, ""};
}

Failure read_failure(const std::filesystem::path& path) {
  try {
    mocapkf::io::read_bvh(path);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path.string());
    return {e.kind(), e.line(), e.column(), e.what()};
  }
  ADD_FAILURE() << "no ParseError for " << path;
  return {Kind::UnknownFormat, -1, -1, ""};
}

TEST(BvhErrors, TheBaseTextIsValid) {
  const auto clip = mocapkf::io::parse_bvh(kGood, "mem.bvh");
  EXPECT_EQ(clip.frames(), 3);
  EXPECT_EQ(clip.channels(), 9);
}

struct BadFile {
  const char* name;
  Kind kind;
  int line;
  int column;
  const char* message_part;  // a phrase the message must contain
};

void PrintTo(const BadFile& b, std::ostream* os) { *os << b.name; }

class BadFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadFileTest, ReportsKindAndPosition) {
  const BadFile& bad = GetParam();
  const Failure f = read_failure(kBad / bad.name);
  EXPECT_EQ(f.kind, bad.kind) << f.message;
  EXPECT_EQ(f.line, bad.line) << f.message;
  EXPECT_EQ(f.column, bad.column) << f.message;
  EXPECT_NE(f.message.find(bad.message_part), std::string::npos) << f.message;
  // The message starts with file:line:column.
  std::ostringstream where;
  where << (kBad / bad.name).string();
  if (bad.line > 0) where << ':' << bad.line << ':' << bad.column;
  where << ": ";
  EXPECT_EQ(f.message.rfind(where.str(), 0), 0u) << f.message;
}

INSTANTIATE_TEST_SUITE_P(
    BadFiles, BadFileTest,
    ::testing::Values(
        BadFile{"bad_offset.bvh", Kind::BadNumber, 8, 12, "'five'"}, BadFile{"binary.bvh", Kind::Binary, 2, 10, "0x00"},
        BadFile{"channel_count_mismatch.bvh", Kind::Syntax, 9, 12, "declares 3 channel(s) in joint Chest but lists 2"},
        BadFile{"duplicate_joint.bvh", Kind::DuplicateJoint, 11, 8, "'Chest' is used twice (first at line 6)"},
        BadFile{"empty.bvh", Kind::Empty, 0, 0, "empty"},
        BadFile{"eof_in_hierarchy.bvh", Kind::Syntax, 10, 1, "inside joint Chest"},
        BadFile{"extra_close_brace.bvh", Kind::Syntax, 16, 1, "unbalanced '}'"},
        BadFile{"frame_time_zero.bvh", Kind::BadNumber, 18, 13, "positive"},
        BadFile{"frame_too_long.bvh", Kind::FrameLength, 20, 65, "line 20 has 10 values; frame 2 of 3 needs 9"},
        BadFile{"frame_too_short.bvh", Kind::FrameLength, 20, 57, "line 20 has 8 values; frame 2 of 3 needs 9"},
        BadFile{"inf_value.bvh", Kind::BadNumber, 21, 52, "found '-inf' (NaN and infinite values are not allowed)"},
        BadFile{"missing_motion.bvh", Kind::MissingMotion, 16, 1, "no MOTION section"},
        BadFile{"multiple_roots.bvh", Kind::MultipleRoots, 16, 1, "exactly one root"},
        BadFile{"nan_value.bvh", Kind::BadNumber, 20, 23, "Hips.Zrotation (channel 4) in frame 2 of 3, found 'nan'"},
        BadFile{"not_bvh.bvh", Kind::Syntax, 1, 1, "expected HIERARCHY"},
        BadFile{"too_large.bvh", Kind::TooLarge, 17, 9, "'Frames: 999999999'"},
        BadFile{"truncated_frames.bvh", Kind::Truncated, 22, 1, "after 3 complete frame(s) of the 5 declared"},
        BadFile{"truncated_mid_frame.bvh", Kind::Truncated, 21, 30,
                "middle of frame 3 of 3 (4 of 9 values) after 2 complete"},
        BadFile{"unbalanced_braces.bvh", Kind::Syntax, 15, 1, "inside joint Hips (opened at line 2): missing '}'"},
        BadFile{"unknown_channel.bvh", Kind::UnknownChannel, 9, 34, "'Wrotation'"},
        BadFile{"whitespace_only.bvh", Kind::Empty, 0, 0, "only whitespace"},
        BadFile{"word_value.bvh", Kind::BadNumber, 19, 51,
                "Chest.Xrotation (channel 8) in frame 1 of 3, found '2.5x'"}),
    [](const auto& info) {
      std::string name = info.param.name;
      return name.substr(0, name.find('.'));
    });

TEST(BvhErrors, EveryBadFileIsCovered) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kBad)) files += entry.path().extension() == ".bvh";
  EXPECT_EQ(files, 22);  // the list above; a new bad file needs a case there
}

TEST(BvhErrors, UnreadablePaths) {
  const Failure missing = read_failure(kBad / "does_not_exist.bvh");
  EXPECT_EQ(missing.kind, Kind::Unreadable);
  EXPECT_EQ(missing.line, 0);
  const Failure directory = read_failure(kBad);
  EXPECT_EQ(directory.kind, Kind::Unreadable);
  EXPECT_NE(directory.message.find("directory"), std::string::npos) << directory.message;
}

TEST(BvhErrors, HugeFrameCountFailsBeforeAllocating) {
  // 999999999 frames × 9 channels would be a 72 GB matrix: TooLarge, not bad_alloc.
  const Failure f = parse_failure(replaced(kGood, "Frames: 3", "Frames: 999999999"));
  EXPECT_EQ(f.kind, Kind::TooLarge);
  EXPECT_EQ(f.line, 17);
  EXPECT_EQ(f.column, 9);
  // Beyond int and beyond 64 bits.
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frames: 3000000000")).kind, Kind::TooLarge);
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frames: 99999999999999999999999")).kind, Kind::TooLarge);
  // More frames declared than present but within what the bytes could hold: truncated.
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frames: 5")).kind, Kind::Truncated);
}

TEST(BvhErrors, SizeBoundIsTight) {
  // Values of 2 bytes each ("0 "): k frames of 9 channels take exactly 18k bytes (the last newline
  // optional), so declaring k parses and declaring k + 1 cannot fit.
  const std::string head = kGood.substr(0, kGood.find("Frames:"));
  std::string data;
  for (int k = 0; k < 4; ++k) data += "0 0 0 0 0 0 0 0 0\n";
  const std::string time = "Frame Time: 0.1\n";
  EXPECT_EQ(mocapkf::io::parse_bvh(head + "Frames: 4\n" + time + data, "mem.bvh").frames(), 4);
  EXPECT_EQ(mocapkf::io::parse_bvh(head + "Frames: 4\n" + time + data.substr(0, data.size() - 1), "mem.bvh").frames(),
            4);
  EXPECT_EQ(parse_failure(head + "Frames: 5\n" + time + data).kind, Kind::TooLarge);
}

TEST(BvhErrors, FrameHeaderNumbers) {
  Failure f = parse_failure(replaced(kGood, "Frames: 3", "Frames: -1"));
  EXPECT_EQ(f.kind, Kind::BadNumber);
  EXPECT_EQ(f.line, 17);
  EXPECT_EQ(f.column, 9);
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frames: 3.5")).kind, Kind::BadNumber);
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frames: lots")).kind, Kind::BadNumber);
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frames:")).kind, Kind::Syntax);
  EXPECT_EQ(parse_failure(replaced(kGood, "Frames: 3", "Frame: 3")).kind, Kind::Syntax);
  f = parse_failure(replaced(kGood, "0.033333", "nan"));
  EXPECT_EQ(f.kind, Kind::BadNumber);
  EXPECT_EQ(f.line, 18);
  EXPECT_EQ(f.column, 13);
  EXPECT_EQ(parse_failure(replaced(kGood, "0.033333", "inf")).kind, Kind::BadNumber);
  EXPECT_EQ(parse_failure(replaced(kGood, "0.033333", "-0.01")).kind, Kind::BadNumber);
  EXPECT_EQ(parse_failure(replaced(kGood, "0.033333", "1e999")).kind, Kind::BadNumber);
  EXPECT_EQ(parse_failure(replaced(kGood, "Frame Time: 0.033333\n", "")).kind, Kind::Syntax);
  f = parse_failure(replaced(kGood, "Frame Time: 0.033333", "Frame Time: 0.033333 fps"));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_EQ(f.column, 22);
}

// Frame 2 (line 20) with its 4th value (column 23) replaced.
std::string with_frame2_value(const std::string& value) {
  return replaced(kGood, "1.0000 90.0000 0.0000 5.0000", "1.0000 90.0000 0.0000 " + value);
}

TEST(BvhErrors, BadValuesInFrames) {
  for (const char* value :
       {"1e999", "1,5", "NaN", "+inf", "Infinity", "-nan", "0x10", "-", ".", "5.0.0", "5e", "--5"}) {
    const Failure f = parse_failure(with_frame2_value(value));
    EXPECT_EQ(f.kind, Kind::BadNumber) << value << ": " << f.message;
    EXPECT_EQ(f.line, 20) << value;
    EXPECT_EQ(f.column, 23) << value;
  }
  // A control byte after the first kilobyte (which the binary check covers) is a bad number.
  const std::string padded = replaced(with_frame2_value("1\x01"), "MOTION", std::string(1100, ' ') + "\nMOTION");
  const Failure f = parse_failure(padded);
  EXPECT_EQ(f.kind, Kind::BadNumber);
  EXPECT_EQ(f.line, 21);
  EXPECT_NE(f.message.find("'1\\x01'"), std::string::npos) << f.message;
}

TEST(BvhErrors, FrameLinesAreLines) {
  // A frame split over two lines: the first line is short.
  Failure f = parse_failure(replaced(kGood, "1.0000 90.0000 0.0000 5.0000 ", "1.0000 90.0000 0.0000 5.0000\n"));
  EXPECT_EQ(f.kind, Kind::FrameLength);
  EXPECT_EQ(f.line, 20);
  EXPECT_EQ(f.column, 29);
  EXPECT_NE(f.message.find("line 20 has 4 values; frame 2 of 3 needs 9"), std::string::npos) << f.message;
  // Two frames on one line.
  f = parse_failure(replaced(kGood, "3.0000\n1.0000", "3.0000 1.0000"));
  EXPECT_EQ(f.kind, Kind::FrameLength);
  EXPECT_EQ(f.line, 19);
  EXPECT_EQ(f.column, 65);
  EXPECT_NE(f.message.find("has 18 values"), std::string::npos) << f.message;
  // An incomplete line after the declared frames is not an ignorable extra frame.
  f = parse_failure(kGood + "3 90 0\n");
  EXPECT_EQ(f.kind, Kind::FrameLength);
  EXPECT_EQ(f.line, 22);
  EXPECT_NE(f.message.find("extra frame line 1 after the 3 declared frames"), std::string::npos) << f.message;
  EXPECT_EQ(parse_failure(kGood + "HIERARCHY\n").kind, Kind::BadNumber);
}

TEST(BvhErrors, PositionsCountCrlfLines) {
  std::string crlf;
  for (char c : with_frame2_value("x")) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const Failure f = parse_failure(crlf);
  EXPECT_EQ(f.kind, Kind::BadNumber);
  EXPECT_EQ(f.line, 20);
  EXPECT_EQ(f.column, 23);
}

TEST(BvhErrors, HierarchyMistakes) {
  Failure f = parse_failure(replaced(kGood, "\tJOINT Chest\n\t{\n", "\tJOINT Chest\n\t{\n\t\tROOT Other\n"));
  EXPECT_EQ(f.kind, Kind::MultipleRoots);
  EXPECT_EQ(f.line, 8);
  EXPECT_EQ(f.column, 3);
  f = parse_failure(replaced(kGood, "\t\t\tOFFSET 0 4 0\n", "\t\t\tOFFSET 0 4 0\n\t\t\tCHANNELS 1 Xrotation\n"));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_NE(f.message.find("End Site of Chest"), std::string::npos) << f.message;
  f = parse_failure(replaced(kGood, "\t\tOFFSET 0 5 0\n", ""));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_EQ(f.line, 13);  // the '}' of Chest
  EXPECT_NE(f.message.find("joint Chest ends without an OFFSET"), std::string::npos) << f.message;
  EXPECT_EQ(parse_failure(replaced(kGood, "End Site", "End Sight")).kind, Kind::Syntax);
  EXPECT_EQ(parse_failure(replaced(kGood, "\tJOINT Chest\n\t{", "\tJOINT Chest\n")).kind, Kind::Syntax);
  f = parse_failure(replaced(kGood, "\tJOINT Chest", "\tJOINT"));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_NE(f.message.find("expected a joint name after JOINT"), std::string::npos) << f.message;
  f = parse_failure(
      replaced(kGood, "Zrotation Xrotation Yrotation\n\t\tEnd", "Zrotation Xrotation Zrotation\n\t\tEnd"));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_NE(f.message.find("listed twice"), std::string::npos) << f.message;
  f = parse_failure(replaced(kGood, "CHANNELS 6 ", "CHANNELS 7 "));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_EQ(f.line, 5);
  EXPECT_EQ(f.column, 11);
  EXPECT_EQ(parse_failure(replaced(kGood, "CHANNELS 6 ", "CHANNELS six ")).kind, Kind::Syntax);
  EXPECT_EQ(parse_failure(replaced(kGood, "\tOFFSET 0 0 0\n", "\tOFFSET 0 0 0\n\tOFFSET 0 0 0\n")).kind, Kind::Syntax);
  EXPECT_EQ(parse_failure(replaced(kGood, "OFFSET 0 4 0", "OFFSET 0 4")).kind, Kind::Syntax);  // then '}'
  EXPECT_EQ(parse_failure(replaced(kGood, "OFFSET 0 4 0", "OFFSET 0 nan 0")).kind, Kind::BadNumber);
  EXPECT_EQ(parse_failure(replaced(kGood, "\t}\n}\n", "\t}\n}\nfoo\n")).kind, Kind::Syntax);
  EXPECT_EQ(parse_failure("HIERARCHY\nMOTION\n").kind, Kind::Syntax);
  EXPECT_EQ(parse_failure(kGood.substr(0, kGood.find("MOTION") + 7)).kind, Kind::Syntax);  // MOTION, then nothing
  // The end of the text anywhere inside the hierarchy is a syntax error, never a crash.
  const std::size_t motion = kGood.find("MOTION");
  for (std::size_t cut = 1; cut < motion; ++cut) {
    const Failure g = parse_failure(kGood.substr(0, cut));
    if (kGood[cut - 1] == '}' && cut + 1 == motion) {
      EXPECT_EQ(g.kind, Kind::MissingMotion);
    } else {
      EXPECT_TRUE(g.kind == Kind::Syntax || g.kind == Kind::BadNumber || g.kind == Kind::UnknownChannel)
          << cut << ": " << g.message;
    }
  }
}

TEST(BvhErrors, EveryCutOfTheMotionIsReported) {
  // Cut anywhere after MOTION, the text is an error: too large while the bytes left cannot hold
  // 3 × 9 values of 2 bytes, truncated once they could. Only a cut inside the very last value
  // ("5.0000" read as "5.0") cannot be told from a complete file.
  const std::size_t start = kGood.find("0.0000 90.0000");
  for (std::size_t cut = kGood.find("MOTION"); cut < kGood.size(); ++cut) {
    const std::string text = kGood.substr(0, cut);
    if (cut > kGood.rfind(' ') + 1) {
      EXPECT_EQ(mocapkf::io::parse_bvh(text, "mem.bvh").frames(), 3);
      continue;
    }
    const Failure f = parse_failure(text);
    if (cut >= start) {
      EXPECT_EQ(f.kind, cut - start + 1 >= 2 * 3 * 9 ? Kind::Truncated : Kind::TooLarge) << cut << ": " << f.message;
    }
  }
}

TEST(BvhErrors, MessagesNameWhatWasExpected) {
  Failure f = parse_failure(replaced(kGood, "\tJOINT Chest", "\tJOIN Chest"));
  EXPECT_EQ(f.kind, Kind::Syntax);
  EXPECT_EQ(f.line, 6);
  EXPECT_EQ(f.column, 2);
  EXPECT_NE(f.message.find("expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint Hips, found 'JOIN'"),
            std::string::npos)
      << f.message;
  f = parse_failure("");
  EXPECT_EQ(f.kind, Kind::Empty);
  EXPECT_EQ(f.message, "mem.bvh: the file is empty (0 bytes)");
}

}  // namespace
