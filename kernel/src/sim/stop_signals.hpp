// The signals that end a run early: SIGINT (Ctrl-C), SIGTERM and SIGHUP (the
// terminal went away). A run killed by signals still leaves its summary:
//   1st         the run ends after the current step as if it had reached its
//               end: final frame, checkpoint, summary.json ("interrupted");
//   within kGraceSeconds of the signal that last changed course: ignored.
//               It is the same request again: `timeout` signals the process
//               and then its whole group, and a double Ctrl-C is one wish;
//   2nd, later  what is left of the final output (frames, checkpoint) is
//               skipped, and summary.json is written at once;
//   3rd, later  the process ends at once (the signal's default action).
#pragma once

namespace ovoid::stop {

constexpr double kGraceSeconds = 2;

enum class Action { stop, ignore, cut_short, end_now };

// The decision for a signal, given how many changed course before it (0, 1,
// 2) and the seconds since the last of those. Pure, for tests.
Action on_signal(int changes_before, double seconds_since_last_change);

// Handlers for SIGINT, SIGTERM and SIGHUP (clearing what an earlier run
// noted); release() puts the default actions back.
void install();
void release();

int first_signal();    // the signal that stopped the run; 0: none
bool requested();      // a first signal came: end after the current step
bool cut_short();      // a later second one came: skip the final output

const char* name(int sig);

}  // namespace ovoid::stop
