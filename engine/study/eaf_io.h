#pragma once

// ELAN interoperability (docs/FORMAT.md, "Labels" → "ELAN"): a trial's labels
// as an ELAN Annotation Format 3.0 file (.eaf) and back.
//
// Mapping. **One EAF file per trial**: an EAF document describes one media
// timeline, and ELAN users keep one annotation file per recording (a trial is
// one recording: one video, one timeline). A file for a whole study would
// need a tier per trial × hand on a single timeline whose trials overlap in
// time, which ELAN cannot show usefully. The CLI loops over trials for a study.
//
//   - EAF time 0 is the trial's first frame (t = trial.time.front()), so a
//     screen capture of the trial lines up with the annotations; times are
//     integer milliseconds, rounded to nearest: ms = round((t − t0) · 1000).
//   - one tier per hand, TIER_ID "left" and "right" (both always written, so
//     ELAN shows both tracks even when one is empty);
//   - one ALIGNABLE_ANNOTATION per segment, its value "<phase> <target>",
//     e.g. "pick a3", "place b5", "place hand_left" (a hand-over): the phase
//     and the target in one value, so that a researcher edits one cell in
//     ELAN, and the import is unambiguous (the phase never contains a space;
//     the target is the rest of the value). The tiers' linguistic type has a
//     controlled vocabulary of every valid "<phase> <target>" of the scene, so
//     ELAN offers them in a list;
//   - the HEADER carries PROPERTY "intentscope_trial" = the trial id (checked
//     on import) and "intentscope_time_origin" = t0 in s (informative).
//
// Import back to seconds: t = t0 + ms / 1000, and a time within 0.5 ms of a
// frame time is that frame's time (exactly: the export rounding is at most
// 0.5 ms, so labels on frames — the default labels, anything edited on the
// segment track's frame grid — come back bit-identical). A boundary moved in
// ELAN off the frame grid keeps its millisecond value.

#include <filesystem>
#include <string>
#include <string_view>

#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::study {

struct EafExportOptions {
  std::string author;  ///< ANNOTATION_DOCUMENT AUTHOR (may be empty)
  /// ANNOTATION_DOCUMENT DATE, xs:dateTime ("2026-12-24T10:00:00+00:00");
  /// empty = the current UTC time.
  std::string date;
  /// Optional media file (URL or path) of the trial's video: written as a
  /// MEDIA_DESCRIPTOR so ELAN opens it with the annotations. Empty = none.
  std::string media_url;
};

/// The EAF 3.0 document (UTF-8 XML) of `trial`'s segments in `labels`
/// (segments of other trials are ignored). `study` gives the scene for the
/// controlled vocabulary. XML special characters in ids and values are
/// escaped. The caller writes the text (WriteFileAtomically), e.g. as
/// "<trial id>.eaf".
///
/// Throws std::invalid_argument if `trial` is not in `study`, or a segment of
/// it has non-finite times, a start that is not before its end once both are
/// rounded to milliseconds, or overlaps another segment of the same hand (an
/// ELAN tier cannot hold overlapping annotations).
std::string LabelsToEaf(const Labels& labels, const Study& study, std::string_view trial,
                        const EafExportOptions& options = {});

/// Reads an EAF document (as written by LabelsToEaf, or by ELAN after editing
/// one) back into segments of one trial, ordered by start, then end, then
/// hand (left first) — the order of DefaultLabels. `trial` names the trial; empty = the document's
/// "intentscope_trial" header property (a given trial must match the property
/// when both are present). `file` is the name used in error messages.
///
/// Elements and attributes the mapping does not use (LOCALE, LANGUAGE,
/// CONSTRAINT, CONTROLLED_VOCABULARY, …, TIER's PARTICIPANT or ANNOTATOR) are
/// ignored. Throws intentscope::InputError naming the file, the line and
/// column (1-based, character column) and the element or attribute, for:
/// XML that is not well-formed (or has a DTD), a root other than
/// ANNOTATION_DOCUMENT, TIME_UNITS other than milliseconds, a missing or
/// duplicate time slot, an annotation referencing a slot without TIME_VALUE,
/// a TIME_VALUE that is not a non-negative integer, a tier other than "left" or
/// "right" (or one given twice), a REF_ANNOTATION on them, a value that is not
/// "<pick|place> <target>", a target not valid for the phase and hand (see
/// IsValidTarget), start ≥ end, times outside the trial (first frame − 1 µs …
/// last frame + 1 µs), overlapping annotations of a tier, and an unknown trial
/// (a `trial` argument not in the study: line 0, field "trial"; a header
/// property naming none: the property's line). Never returns partial labels.
Labels LabelsFromEaf(std::string_view text, const Study& study, std::string_view trial, const std::string& file);

/// LabelsFromEaf on the contents of `path` (read as every study file is:
/// a regular file, InputError naming it when it cannot be read).
Labels LabelsFromEafFile(const std::filesystem::path& path, const Study& study, std::string_view trial);

}  // namespace intentscope::study
