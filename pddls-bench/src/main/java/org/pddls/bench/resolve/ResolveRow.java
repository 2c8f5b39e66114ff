package org.pddls.bench.resolve;

import java.util.List;
import java.util.Set;
import org.pddls.bench.Samples;

/**
 * The figures of one case: cold runs (null when not run), the warm library, and the fact check.
 *
 * @param cold wall times of the cold runs, {@code java -jar} (null: not run)
 * @param launcher wall times of the cold runs through the {@code pddls} launcher (AppCDS; null: not run)
 * @param peakRssKb peak RSS of each cold run
 * @param factsAdded facts the runs added (the last run's count), -1 when none ran
 * @param failure why the case has no figures or failed its check (null when it passed)
 */
record ResolveRow(ResolveCase input, Samples cold, List<Long> peakRssKb, Samples launcher,
    WarmResolve.Result warm, int factsAdded, int factsExpected, String failure) {

  /** Checks the facts of every run against the case's expectation; the first disagreement fails the row. */
  static ResolveRow of(ResolveCase c, List<ColdRun.Result> coldRuns, List<ColdRun.Result> launcherRuns,
      WarmResolve.Result warm) {
    String failure = null;
    int added = -1;
    List<ColdRun.Result> all = new java.util.ArrayList<>(coldRuns);
    all.addAll(launcherRuns);
    for (ColdRun.Result r : all) {
      if (r.exitCode() != 0) {
        failure = "cold run exited " + r.exitCode() + ": " + r.stderr().lines()
            .filter(l -> l.contains("error:")).findFirst().orElse(r.stderr().lines().findFirst().orElse(""));
        break;
      }
      failure = failure != null ? failure : check("cold", c.expected(), r.facts());
      added = r.facts().size();
    }
    if (warm != null) {
      failure = failure != null ? failure : check("warm", c.expected(), warm.facts());
      added = warm.facts().size();
    }
    return new ResolveRow(c, walls(coldRuns), coldRuns.stream().map(ColdRun.Result::peakRssKb).toList(),
        walls(launcherRuns), warm, added, c.expected().size(), failure);
  }

  static ResolveRow failed(ResolveCase c, String why) {
    return new ResolveRow(c, null, List.of(), null, null, -1, c.expected().size(), why);
  }

  /** The same figures, failed for {@code why} unless already failed for an earlier reason. */
  ResolveRow failedWith(String why) {
    return new ResolveRow(input, cold, peakRssKb, launcher, warm, factsAdded, factsExpected,
        failure != null ? failure : why);
  }

  /** The same figures without the fact sets (kept for the table while larger cases run). */
  ResolveRow withoutFacts() {
    ResolveCase light = new ResolveCase(input.name(), input.size(), input.domains(), input.problem(),
        input.knowledge(), Set.of(), input.expectedFrom());
    WarmResolve.Result w = warm == null ? null
        : new WarmResolve.Result(warm.prepareNanos(), warm.resolve(), Set.of());
    return new ResolveRow(light, cold, peakRssKb, launcher, w, factsAdded, factsExpected, failure);
  }

  private static Samples walls(List<ColdRun.Result> runs) {
    return runs.isEmpty() ? null : new Samples(runs.stream().mapToDouble(ColdRun.Result::wallNanos).toArray());
  }

  boolean ok() {
    return failure == null;
  }

  long medianPeakRssKb() {
    return peakRssKb.stream().sorted().skip(peakRssKb.size() / 2).findFirst().orElse(-1L);
  }

  private static String check(String run, Set<List<String>> expected, Set<List<String>> actual) {
    return expected.equals(actual) ? null
        : run + " facts differ from the expected: " + AddedFacts.difference(expected, actual);
  }
}
