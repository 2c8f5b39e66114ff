package org.pddls.bench.cold;

import org.pddls.bench.Samples;

/**
 * One contender on one case: its wall and CPU (user + system, GNU time; NaN without it) times and the facts it
 * added, or why it was not measured.
 */
record ColdOutcome(Samples wall, Samples cpu, long facts, String failure) {

  /** The median in seconds, or null when not measured. */
  Double medianSeconds() {
    return wall == null ? null : wall.median() / 1e9;
  }
}
