// Two players of the same scene stepping together, without a window: the reference's render
// and a student's (or any two traces), one timeline. The reference leads; after each of its
// moves the student's side goes to the same step by meaning (the same object, mesh vertex,
// triangle and clip part, scanline row, pixel column), not by number: a wrong function can
// change how long a span is, and then the step numbers part. The first record where the
// traces differ (compare_traces) and the pixels whose colours differ are found once, when
// the pair is opened. player_pair_view.cpp draws the pair; the tests drive this class.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/app/labels.h"
#include "shadelab/app/player.h"
#include "shadelab/trace_compare.h"

namespace shadelab::app {

// How the student's side follows the reference's step.
enum class Follow : std::uint8_t {
    Same,     // the student's trace has the same step: it shows it
    Parent,   // not that step (its span has no pixel at that column, the scanline is not
              // there): it shows the nearest step that contains it (the scanline, the triangle,
              // the object)
    Missing,  // not even the object: it stays where it was
};

struct StepMatch {
    std::optional<std::uint64_t> step;  // in the player followed into
    Follow how = Follow::Missing;
};
// The step of `to` that is the one `from` is at now.
StepMatch same_step(const Player& from, const Player& to);

// What the pair is for: a student's render graded against the reference (an exercise: the
// words are "expected" and "got", the differing pixels tinted), or two traces compared, neither
// the answer (a flat render beside a Gouraud one: neutral words, left and right, and the tint
// off until asked for, as it would hide the very difference being looked at).
enum class PairRole : std::uint8_t { Graded, Compared };

class SideBySide {
public:
    // The pair: both players already opened. Throws InputError(BadArgument) naming the
    // student's label when the images differ in size (they cannot be compared pixel by pixel),
    // and then keeps what it had.
    void open(std::shared_ptr<Player> reference, std::shared_ptr<Player> student,
              PairRole role = PairRole::Compared);
    PairRole role() const { return role_; }
    void close();
    bool active() const { return reference_ && student_; }
    Player& reference() { return *reference_; }
    const Player& reference() const { return *reference_; }
    Player& student() { return *student_; }
    const Player& student() const { return *student_; }

    // Moves the student's side to the reference's step (cheap when the reference has not
    // moved since the last call). A re-traced reference is compared again first; if its size
    // no longer matches, the pair closes (active() turns false).
    Follow follow();
    Follow last_follow() const { return follow_; }
    // The reference's step, then one step of grain g in direction dir, and the student's side
    // after it (the timeline's buttons and keys do the same through the reference).
    bool step(Grain g, int dir);
    void seek(std::uint64_t k);

    // The first record where the traces differ, or none when they agree.
    const std::optional<TraceDifference>& first_difference() const { return first_; }
    // Both sides to the first difference (each to its own record); false when there is
    // none, or it is a difference in the number of records (nothing to seek to).
    bool go_to_first_difference();
    // The pixels whose final colours differ (differing_pixels of the two players' final
    // colours, the grader's count too): one byte per pixel, row-major from the top.
    const std::vector<std::uint8_t>& mask() const { return mask_; }
    std::size_t differing_pixel_count() const { return differing_; }
    bool differs_at(int x, int y) const;

private:
    void compare();
    std::shared_ptr<Player> reference_, student_;
    std::optional<TraceDifference> first_;
    std::vector<std::uint8_t> mask_;
    std::size_t differing_ = 0;
    PairRole role_ = PairRole::Compared;
    std::uint64_t compared_generation_[2] = {~0ull, ~0ull};
    std::uint64_t followed_k_ = ~0ull, followed_generation_ = ~0ull;
    Follow follow_ = Follow::Missing;
};

// The formula panel of the pair: both derivations at the step, line by line, each line of
// the student's paired with the reference's line of the same formula; `differs` marks the
// lines whose numbers differ (a line only one side has differs too).
struct ComparedLine {
    bool formula = false;  // a formula (else a statement or heading)
    bool differs = false;
    std::string text;
};
struct ComparedFormulas {
    std::string heading;  // the step, named
    std::vector<ComparedLine> reference, student;
};
ComparedFormulas compare_formula_text(const Player& reference, const Player& student,
                                      Language lang);

// The words of the pair's status line: where the first difference is and what differs there
// (graded: "first difference: scanline y = 4 of triangle 0 of object 0 (scanlines): I_a
// expected (0.925, …), got (0.570, …)"; compared: "…: I_a left (0.925, …), right (0.570,
// …)"), or that the traces agree; and how many pixels differ.
std::string difference_summary(const SideBySide& pair, Language lang);

}  // namespace shadelab::app
