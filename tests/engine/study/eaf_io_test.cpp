#include "engine/study/eaf_io.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/sim/simulate.h"

namespace intentscope::study {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// One participant, two trials per block (8 trials, both one-handed and
// hand-over blocks), simulated once for the whole suite.
const Study& SmallStudy() {
  static const Study study = [] {
    sim::SimulationOptions options;
    options.scene = sim::LoadDefaultScene();
    options.participants = 1;
    options.trials_per_block = 2;
    options.seed = 7;
    options.threads = 2;
    return sim::SimulateStudy(options);
  }();
  return study;
}

const Trial& FirstTrial() { return SmallStudy().participants.at(0).blocks.at(0).trials.at(0); }

EafExportOptions FixedOptions() {
  EafExportOptions o;
  o.author = "test";
  o.date = "2026-12-24T10:00:00+00:00";
  return o;
}

Labels OfTrial(const Labels& labels, const std::string& trial) {
  Labels out;
  for (const Segment& s : labels)
    if (s.trial == trial) out.push_back(s);
  return out;
}

// 1-based line of the first occurrence of `needle` in `text`.
std::size_t LineOf(std::string_view text, std::string_view needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string_view::npos) << needle;
  std::size_t line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

TEST(EafExportTest, RoundTripOfTheDefaultLabelsGivesTheSameFrames) {
  const Study& study = SmallStudy();
  const Labels labels = DefaultLabels(study);
  std::size_t trials = 0;
  for (const Participant& p : study.participants)
    for (const Block& b : p.blocks)
      for (const Trial& t : b.trials) {
        ++trials;
        const Labels expected = OfTrial(labels, t.info.id);
        ASSERT_FALSE(expected.empty()) << t.info.id;
        const std::string eaf = LabelsToEaf(labels, study, t.info.id, FixedOptions());
        const Labels back = LabelsFromEaf(eaf, study, "", "x.eaf");  // trial from the header
        ASSERT_EQ(back.size(), expected.size()) << t.info.id;
        for (std::size_t k = 0; k < back.size(); ++k) {
          SCOPED_TRACE(t.info.id + " segment " + std::to_string(k));
          EXPECT_EQ(back[k].trial, expected[k].trial);
          EXPECT_EQ(back[k].hand, expected[k].hand);
          EXPECT_EQ(back[k].phase, expected[k].phase);
          EXPECT_EQ(back[k].target, expected[k].target);
          EXPECT_LE(std::abs(back[k].start - expected[k].start), 0.5e-3);
          EXPECT_LE(std::abs(back[k].end - expected[k].end), 0.5e-3);
          // Default labels sit on frames, and come back exactly on them.
          EXPECT_EQ(back[k].start, expected[k].start);
          EXPECT_EQ(back[k].end, expected[k].end);
        }
        // Export → import → export is a fixed point.
        EXPECT_EQ(LabelsToEaf(back, study, t.info.id, FixedOptions()), eaf);
      }
  EXPECT_EQ(trials, 8u);
}

TEST(EafExportTest, WritesTheEaf30Structure) {
  const Study& study = SmallStudy();
  const Trial& trial = FirstTrial();  // a right-handed trial
  const std::string eaf = LabelsToEaf(DefaultLabels(study), study, trial.info.id, FixedOptions());
  EXPECT_THAT(eaf, HasSubstr("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ANNOTATION_DOCUMENT "
                             "AUTHOR=\"test\" DATE=\"2026-12-24T10:00:00+00:00\" FORMAT=\"3.0\" "
                             "VERSION=\"3.0\""));
  EXPECT_THAT(eaf, HasSubstr("xsi:noNamespaceSchemaLocation=\"http://www.mpi.nl/tools/elan/"
                             "EAFv3.0.xsd\""));
  EXPECT_THAT(eaf, HasSubstr("<HEADER MEDIA_FILE=\"\" TIME_UNITS=\"milliseconds\">"));
  EXPECT_THAT(eaf, HasSubstr("<TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"0\"/>"));
  EXPECT_THAT(eaf, HasSubstr("TIER_ID=\"left\"/>")) << "the idle hand's tier is written empty";
  EXPECT_THAT(eaf, HasSubstr("TIER_ID=\"right\">"));
  EXPECT_THAT(eaf, HasSubstr("<ANNOTATION_VALUE>pick " + trial.info.pick_target + "</"));
  EXPECT_THAT(eaf, HasSubstr("<ANNOTATION_VALUE>place " + trial.info.place_target + "</"));
  EXPECT_THAT(eaf, HasSubstr("LINGUISTIC_TYPE_ID=\"intentscope-segment\" TIME_ALIGNABLE=\"true\""));
  EXPECT_THAT(eaf, HasSubstr("STEREOTYPE=\"Included_In\""));
  EXPECT_THAT(eaf, HasSubstr("LANG_REF=\"und\">place hand_left</CVE_VALUE>"));
  EXPECT_THAT(eaf, HasSubstr("LANG_REF=\"und\">pick a0</CVE_VALUE>"));
  EXPECT_THAT(eaf, Not(HasSubstr("MEDIA_DESCRIPTOR")));
  // Time slots are in time order with integer milliseconds.
  const Labels mine = OfTrial(DefaultLabels(study), trial.info.id);
  EXPECT_THAT(eaf, HasSubstr("TIME_VALUE=\"" + std::to_string(std::llround(mine[0].end * 1000)) + "\"/>"));

  EafExportOptions with_media = FixedOptions();
  with_media.media_url = "file:///data/P01-right-00.mp4";
  EXPECT_THAT(LabelsToEaf(mine, study, trial.info.id, with_media),
              HasSubstr("<MEDIA_DESCRIPTOR MEDIA_URL=\"file:///data/P01-right-00.mp4\" "
                        "MIME_TYPE=\"video/mp4\"/>"));
}

TEST(EafExportTest, EscapesXmlSpecialCharacters) {
  Study study = SmallStudy();
  Trial& trial = study.participants[0].blocks[0].trials[0];
  const std::string id = "P01 <\"&'> 00";
  trial.info.id = id;
  trial.info.participant = "P&1";
  Labels labels = DefaultLabels(trial);
  EafExportOptions options = FixedOptions();
  options.author = "Ann & <Bob>";
  const std::string eaf = LabelsToEaf(labels, study, id, options);
  EXPECT_THAT(eaf, HasSubstr("AUTHOR=\"Ann &amp; &lt;Bob&gt;\""));
  EXPECT_THAT(eaf, HasSubstr(">P01 &lt;&quot;&amp;&apos;&gt; 00</PROPERTY>"));
  EXPECT_THAT(eaf, HasSubstr("PARTICIPANT=\"P&amp;1\""));
  const Labels back = LabelsFromEaf(eaf, study, "", "x.eaf");
  ASSERT_EQ(back.size(), labels.size());
  EXPECT_EQ(back[0].trial, id);
}

TEST(EafExportTest, OffGridTimesKeepTheirMilliseconds) {
  const Study& study = SmallStudy();
  const Trial& trial = FirstTrial();
  ASSERT_EQ(trial.time.front(), 0.0);
  // 0.1234 s → 123 ms, 2 ms from the nearest 120 Hz frame (0.125 s): kept.
  // 0.3336 s → 334 ms, 0.67 ms from 0.333333 s: kept as 0.334.
  // 0.4171 s → 417 ms, 0.33 ms from the frame at 0.416667 s: snapped onto it.
  const Labels labels = {{trial.info.id, Hand::kRight, Phase::kPick, 0.1234, 0.3336, "a0"},
                         {trial.info.id, Hand::kRight, Phase::kPlace, 0.3336, 0.4171, "b2"}};
  const Labels back = LabelsFromEaf(LabelsToEaf(labels, study, trial.info.id), study, trial.info.id, "x.eaf");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].start, 0.123);
  EXPECT_DOUBLE_EQ(back[0].end, 0.334);
  EXPECT_DOUBLE_EQ(back[1].start, 0.334);
  EXPECT_EQ(back[1].end, trial.time[50]);
}

TEST(EafExportTest, RefusesWhatAnElanTierCannotHold) {
  const Study& study = SmallStudy();
  const std::string id = FirstTrial().info.id;
  const Labels overlapping = {{id, Hand::kRight, Phase::kPick, 0.0, 1.0, "a0"},
                              {id, Hand::kRight, Phase::kPlace, 0.9, 1.5, "b0"}};
  EXPECT_THROW(LabelsToEaf(overlapping, study, id), std::invalid_argument);
  const Labels too_short = {{id, Hand::kRight, Phase::kPick, 0.1, 0.1002, "a0"}};
  EXPECT_THROW(LabelsToEaf(too_short, study, id), std::invalid_argument);
  EXPECT_THROW(LabelsToEaf({}, study, "no such trial"), std::invalid_argument);
  // The other hand may overlap: it is another tier.
  const Labels two_hands = {{id, Hand::kRight, Phase::kPick, 0.0, 1.0, "a0"},
                            {id, Hand::kLeft, Phase::kPick, 0.5, 1.5, "a1"}};
  EXPECT_NO_THROW(LabelsToEaf(two_hands, study, id));
}

// ------------------------------------------------------------------ import --

// A hand-made EAF document for the first trial, in the shape ELAN saves it
// (BOM, CRLF, LOCALE, tier attributes and a comment the import ignores).
std::string HandMade(const std::string& slots, const std::string& tiers) {
  return "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
         "<ANNOTATION_DOCUMENT AUTHOR=\"\" DATE=\"2026-01-01T00:00:00+01:00\" FORMAT=\"3.0\"\r\n"
         "    VERSION=\"3.0\" xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\r\n"
         "  <HEADER MEDIA_FILE=\"\" TIME_UNITS=\"milliseconds\">\r\n"
         "    <MEDIA_DESCRIPTOR MEDIA_URL=\"file:///v.mp4\" MIME_TYPE=\"video/mp4\"/>\r\n"
         "    <PROPERTY NAME=\"URN\">urn:nl-mpi-tools-elan-eaf:1234</PROPERTY>\r\n"
         "  </HEADER>\r\n"
         "  <TIME_ORDER>\r\n" +
         slots + "  </TIME_ORDER>\r\n" + tiers +
         "  <!-- ELAN writes its types here -->\r\n"
         "  <LINGUISTIC_TYPE GRAPHIC_REFERENCES=\"false\" LINGUISTIC_TYPE_ID=\"default-lt\" "
         "TIME_ALIGNABLE=\"true\"/>\r\n"
         "  <LOCALE COUNTRY_CODE=\"US\" LANGUAGE_CODE=\"en\"/>\r\n"
         "</ANNOTATION_DOCUMENT>\r\n";
}

const std::string kSlots =
    "    <TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"0\"/>\r\n"
    "    <TIME_SLOT TIME_SLOT_ID=\"ts2\" TIME_VALUE=\"500\"/>\r\n"
    "    <TIME_SLOT TIME_SLOT_ID=\"ts3\" TIME_VALUE=\"900\"/>\r\n"
    "    <TIME_SLOT TIME_SLOT_ID=\"ts4\"/>\r\n";

std::string Tier(const std::string& id, const std::string& annotations) {
  return "  <TIER ANNOTATOR=\"ann\" DEFAULT_LOCALE=\"en\" LINGUISTIC_TYPE_REF=\"default-lt\" "
         "TIER_ID=\"" +
         id + "\">\r\n" + annotations + "  </TIER>\r\n";
}

std::string Annotation(const std::string& ref1, const std::string& ref2, const std::string& value) {
  return "    <ANNOTATION>\r\n"
         "      <ALIGNABLE_ANNOTATION ANNOTATION_ID=\"a1\" TIME_SLOT_REF1=\"" +
         ref1 + "\" TIME_SLOT_REF2=\"" + ref2 +
         "\">\r\n"
         "        <ANNOTATION_VALUE>" +
         value +
         "</ANNOTATION_VALUE>\r\n"
         "      </ALIGNABLE_ANNOTATION>\r\n"
         "    </ANNOTATION>\r\n";
}

class EafImportTest : public ::testing::Test {
 protected:
  const Study& study_ = SmallStudy();
  const std::string trial_ = FirstTrial().info.id;

  // Expects the import of `text` to fail at `needle`'s line, naming `field`.
  void ExpectError(const std::string& text, std::string_view needle, const std::string& field,
                   const std::string& problem, const std::string& trial = "") {
    try {
      LabelsFromEaf(text, study_, trial.empty() ? trial_ : trial, "edited.eaf");
      ADD_FAILURE() << "no error for " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "edited.eaf");
      EXPECT_EQ(e.line(), LineOf(text, needle)) << e.what();
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_THAT(e.problem(), HasSubstr(problem)) << e.what();
      EXPECT_THAT(e.what(), HasSubstr("edited.eaf:" + std::to_string(e.line()) + ":"));
    }
  }
};

TEST_F(EafImportTest, ReadsAnElanStyleFile) {
  const std::string text = HandMade(
      kSlots, Tier("right", Annotation("ts2", "ts3", "  place   b1 ") + Annotation("ts1", "ts2", "pick a&#51;")) +
                  Tier("left", ""));
  const Labels labels = LabelsFromEaf(text, study_, trial_, "edited.eaf");
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].phase, Phase::kPick);
  EXPECT_EQ(labels[0].target, "a3") << "character references are decoded";
  EXPECT_EQ(labels[0].start, 0.0);
  EXPECT_EQ(labels[0].end, FirstTrial().time[60]) << "500 ms is frame 60";
  EXPECT_EQ(labels[1].phase, Phase::kPlace);
  EXPECT_EQ(labels[1].target, "b1");
  EXPECT_EQ(labels[1].trial, trial_);
  EXPECT_EQ(labels[1].end, FirstTrial().time[108]);
}

TEST_F(EafImportTest, MissingTimeSlotNamesTheAttribute) {
  const std::string text = HandMade(kSlots, Tier("right", Annotation("ts1", "ts9", "pick a3")));
  ExpectError(text, "TIME_SLOT_REF2=\"ts9\"", "TIME_SLOT_REF2", "no time slot 'ts9'");
}

TEST_F(EafImportTest, SlotWithoutValueIsRefused) {
  const std::string text = HandMade(kSlots, Tier("right", Annotation("ts1", "ts4", "pick a3")));
  ExpectError(text, "TIME_SLOT_REF2=\"ts4\"", "TIME_SLOT_REF2", "has no TIME_VALUE");
}

TEST_F(EafImportTest, UnknownTierNamesTheTierId) {
  const std::string text = HandMade(kSlots, Tier("right", "") + Tier("notes", ""));
  ExpectError(text, "TIER_ID=\"notes\"", "TIER_ID", "unknown tier 'notes'");
  try {
    LabelsFromEaf(text, study_, trial_, "edited.eaf");
  } catch (const InputError& e) {
    const std::string line =
        "  <TIER ANNOTATOR=\"ann\" DEFAULT_LOCALE=\"en\" "
        "LINGUISTIC_TYPE_REF=\"default-lt\" ";
    EXPECT_EQ(e.column(), line.size() + 1) << "the character column of TIER_ID";
  }
  const std::string twice = HandMade(kSlots, Tier("right", "") + Tier("right", ""));
  const std::string_view second = std::string_view(twice).substr(twice.find("</TIER>") + 9);
  ExpectError(twice, second, "TIER_ID", "appears twice");
}

TEST_F(EafImportTest, BadValuesNameTheAnnotationValue) {
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "grab a3"))), "<ANNOTATION_VALUE>",
              "ANNOTATION_VALUE", "expected '<pick|place> <target>'");
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "pick"))), "<ANNOTATION_VALUE>",
              "ANNOTATION_VALUE", "expected '<pick|place> <target>'");
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "pick b3"))), "<ANNOTATION_VALUE>",
              "ANNOTATION_VALUE", "unknown target 'b3'");
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "place hand_right"))), "<ANNOTATION_VALUE>",
              "ANNOTATION_VALUE", "unknown target 'hand_right'");
}

TEST_F(EafImportTest, BadTimesAreRefused) {
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts2", "ts1", "pick a3"))), "<ALIGNABLE_ANNOTATION",
              "TIME_SLOT_REF2", "not after start");
  const std::string two = Annotation("ts1", "ts3", "pick a3") + Annotation("ts2", "ts3", "place b1");
  const std::string text = HandMade(kSlots, Tier("right", two));
  const auto second = text.find("<ALIGNABLE_ANNOTATION", text.find("<ALIGNABLE_ANNOTATION") + 1);
  ExpectError(text, std::string_view(text).substr(second), "ALIGNABLE_ANNOTATION", "overlaps");
  const std::string far =
      "    <TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"0\"/>\r\n"
      "    <TIME_SLOT TIME_SLOT_ID=\"ts2\" TIME_VALUE=\"999999\"/>\r\n";
  ExpectError(HandMade(far, Tier("right", Annotation("ts1", "ts2", "pick a3"))), "<ALIGNABLE_ANNOTATION",
              "TIME_SLOT_REF2", "after the trial's last frame");
  const std::string bad = "    <TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1.5\"/>\r\n";
  ExpectError(HandMade(bad, ""), "TIME_VALUE=\"1.5\"", "TIME_VALUE", "non-negative integer");
  const std::string dup =
      "    <TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"1\"/>\r\n"
      "    <TIME_SLOT TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"2\"/>\r\n";
  ExpectError(HandMade(dup, ""), "\"2\"", "TIME_SLOT_ID", "duplicate time slot");
}

TEST_F(EafImportTest, MalformedXmlNamesLineAndElement) {
  std::string text = HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "pick a3")));
  text.replace(text.find("</ALIGNABLE_ANNOTATION>"), 23, "</ALIGNABLE>");
  ExpectError(text, "</ALIGNABLE>", "ALIGNABLE", "does not match <ALIGNABLE_ANNOTATION>");
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "pick a&b"))), "<ANNOTATION_VALUE>",
              "ANNOTATION_VALUE", "");
  ExpectError(HandMade(kSlots, Tier("right", Annotation("ts1", "ts2", "pick a3 <"))), "<ANNOTATION_VALUE>", "",
              "expected an element name");
  std::string dtd = HandMade(kSlots, "");
  dtd.insert(dtd.find("<ANNOTATION_DOCUMENT"), "<!DOCTYPE x [<!ENTITY e \"boom\">]>\r\n");
  ExpectError(dtd, "<!DOCTYPE", "DOCTYPE", "not supported");
  const std::string full = HandMade(kSlots, "");
  ExpectError(full.substr(0, full.rfind("</ANNOTATION_DOCUMENT>")), "<ANNOTATION_DOCUMENT", "ANNOTATION_DOCUMENT",
              "is not closed");
  std::string units = HandMade(kSlots, "");
  units.replace(units.find("milliseconds"), 12, "PAL-frames");
  ExpectError(units, "TIME_UNITS", "TIME_UNITS", "expected milliseconds");
}

TEST_F(EafImportTest, TheTrialComesFromTheHeaderOrMustMatchIt) {
  const std::string eaf = LabelsToEaf(DefaultLabels(study_), study_, trial_, FixedOptions());
  const std::string other = study_.participants[0].blocks[1].trials[0].info.id;
  ExpectError(eaf, "<PROPERTY NAME=\"intentscope_trial\"", "intentscope_trial",
              "is for trial '" + trial_ + "', not '" + other + "'", other);
  try {
    LabelsFromEaf(HandMade(kSlots, ""), study_, "", "x.eaf");
    ADD_FAILURE() << "no trial";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("no trial given"));
  }
  EXPECT_TRUE(LabelsFromEaf(HandMade(kSlots, ""), study_, trial_, "x.eaf").empty());
  try {
    LabelsFromEaf(HandMade(kSlots, ""), study_, "P99-right-00", "x.eaf");
    ADD_FAILURE() << "unknown trial";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(e.field(), "trial");
    EXPECT_THAT(e.problem(), HasSubstr("no trial 'P99-right-00'"));
  }
  std::string renamed = LabelsToEaf(DefaultLabels(study_), study_, trial_, FixedOptions());
  renamed.replace(renamed.find(">" + trial_ + "<"), trial_.size() + 2, ">P99-right-00<");
  try {
    LabelsFromEaf(renamed, study_, "", "x.eaf");
    ADD_FAILURE() << "unknown trial in the header";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), LineOf(renamed, "intentscope_trial"));
    EXPECT_EQ(e.field(), "intentscope_trial");
    EXPECT_THAT(e.problem(), HasSubstr("no trial 'P99-right-00'"));
  }
}

}  // namespace
}  // namespace intentscope::study
