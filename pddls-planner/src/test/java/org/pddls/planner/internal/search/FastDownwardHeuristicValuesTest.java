package org.pddls.planner.internal.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.testing.CorpusManifest;
import org.pddls.planner.external.FastDownwardPlanner;

/**
 * Our heuristic values at the initial state against Fast Downward's on corpus tasks, action costs
 * counted as one (as lama-first counts them). Fast Downward evaluates the same initial state with
 * {@code add()}, {@code hmax()}, {@code ff()} and {@code landmark_sum(lm_rhw())}; skipped where Fast
 * Downward or the corpus is absent.
 *
 * <p>What must agree, and why:
 * <ul>
 *   <li>Tasks are compared only where Fast Downward's translator compiled no axioms (it turns
 *       universally quantified preconditions into derived facts, another task).
 *   <li>h_max: equal. It depends on nothing but the relaxed task's reachability costs.
 *   <li>h_add: equal where the translator removed no proposition; elsewhere ours may be lower, never
 *       higher: its reachability over finite-domain variables removes values (and the effects reaching
 *       them) that our STRIPS relaxation keeps, which only raises costs.
 *   <li>h_FF: the relaxed plan depends on which of equally cheap supporters is taken, which depends on
 *       each planner's operator order: within {@value #FF_TOLERANCE} of Fast Downward's (or 2), and equal
 *       on at least two thirds of the tasks.
 *   <li>Landmark count: RHW's fact and disjunctive landmarks are ours; Fast Downward also finds landmarks
 *       in the domain transition graphs of its finite-domain variables, which we have not. So ours is at
 *       most Fast Downward's (a higher count would hint at a fact that is no landmark), and equal on at
 *       least {@value #LANDMARKS_EQUAL} of the tasks.
 * </ul>
 */
class FastDownwardHeuristicValuesTest {

  private static final double FF_TOLERANCE = 0.25;
  private static final double LANDMARKS_EQUAL = 0.8;

  /** Small tasks of many domains (each a second or two of Fast Downward). */
  private static final List<String> TASKS = List.of(
      "ipc-1998--gripper-round-1-strips/instance-1.pddl",
      "ipc-1998--gripper-round-1-strips/instance-3.pddl",
      "ipc-1998--logistics-round-1-strips/instance-31.pddl",
      "ipc-1998--mystery-round-1-strips/instance-1.pddl",
      "ipc-1998--mystery-round-1-strips/instance-28.pddl",
      "ipc-2000--blocks-strips-typed/instance-3.pddl",
      "ipc-2000--blocks-strips-typed/instance-6.pddl",
      "ipc-2000--elevator-strips-simple-untyped/instance-1.pddl",
      "ipc-2000--logistics-strips-typed/instance-1.pddl",
      "ipc-2002--depots-strips-automatic/instance-1.pddl",
      "ipc-2002--depots-strips-automatic/instance-2.pddl",
      "ipc-2002--driverlog-strips-automatic/instance-2.pddl",
      "ipc-2002--driverlog-strips-automatic/instance-3.pddl",
      "ipc-2002--satellite-strips-automatic/instance-2.pddl",
      "ipc-2002--satellite-strips-automatic/instance-3.pddl",
      "ipc-2002--zenotravel-strips-automatic/instance-5.pddl",
      "ipc-2002--freecell-strips-automatic/instance-1.pddl",
      "ipc-2004--airport-nontemporal-strips/instance-1.pddl",
      "ipc-2004--pipesworld-no-tankage-nontemporal-strips/instance-2.pddl",
      "ipc-2006--tpp-propositional/instance-3.pddl",
      "ipc-2008--sokoban-sequential-satisficing-strips/instance-3.pddl",
      "ipc-2008--woodworking-sequential-satisficing-strips/instance-21.pddl",
      "ipc-2014--child-snack-sequential-satisficing/instance-1.pddl",
      "ipc-2014--city-car-sequential-satisficing/instance-1.pddl",
      "ipc-2014--tetris-sequential-satisficing/instance-1.pddl");

  private static final String SEARCH = "let(hff, eval_modify_costs(ff(), cost_type=one),"
      + " let(hadd, eval_modify_costs(add(), cost_type=one),"
      + " let(hmax, eval_modify_costs(hmax(), cost_type=one),"
      + " let(hlm, eval_modify_costs(landmark_sum(lm_factory=lm_rhw()), cost_type=one),"
      + " eager_greedy([hff, hadd, hmax, hlm], bound=0)))))";

  @TempDir Path work;

  /** Fast Downward's values at the initial state, and what its translator did. */
  record FdValues(double add, double max, double ff, double landmarkCount, int axioms, int propositionsRemoved) {}

  @Test
  void initialValuesAgreeWithFastDownward() throws Exception {
    CorpusManifest corpus = CorpusManifest.require();
    Optional<Path> driver = FastDownwardPlanner.builder().build().locate();
    assumeTrue(driver.isPresent(),
        "Fast Downward is not installed: pip install up-fast-downward, or set PDDLS_FAST_DOWNWARD");
    List<String> failures = new ArrayList<>();
    int compared = 0;
    int ffEqual = 0;
    int landmarksEqual = 0;
    StringBuilder table = new StringBuilder(String.format("%-66s %15s %15s %11s %11s%n", "task",
        "h_add ours/FD", "h_max", "h_FF", "lmcount"));
    for (String name : TASKS) {
      CorpusManifest.Pair pair = corpus.pair(name);
      FdValues fd = fastDownward(driver.get(), pair.domain(), pair.problem());
      OurInitialValues ours = OurInitialValues.of(pair.domain(), pair.problem());
      table.append(String.format("%-66s %7.0f/%-7.0f %7.0f/%-7.0f %5.0f/%-5.0f %5.0f/%-5.0f%s%n", name,
          ours.add(), fd.add(), ours.max(), fd.max(), ours.ff(), fd.ff(), ours.landmarkCount(),
          fd.landmarkCount(), fd.axioms() > 0 ? "  (axioms: not compared)" : ""));
      if (fd.axioms() > 0) {
        continue;
      }
      compared++;
      if (ours.max() != fd.max()) {
        failures.add(name + ": h_max " + ours.max() + ", Fast Downward " + fd.max());
      }
      if (fd.propositionsRemoved() == 0 ? ours.add() != fd.add() : ours.add() > fd.add()) {
        failures.add(name + ": h_add " + ours.add() + ", Fast Downward " + fd.add());
      }
      if (Math.abs(ours.ff() - fd.ff()) > Math.max(2, FF_TOLERANCE * fd.ff())) {
        failures.add(name + ": h_FF " + ours.ff() + ", Fast Downward " + fd.ff());
      }
      if (ours.ff() < ours.max() || ours.ff() > ours.add()) {
        failures.add(name + ": h_FF " + ours.ff() + " outside [h_max, h_add]");
      }
      ffEqual += ours.ff() == fd.ff() ? 1 : 0;
      if (ours.landmarkCount() > fd.landmarkCount()) {
        failures.add(name + ": landmark count " + ours.landmarkCount() + ", Fast Downward " + fd.landmarkCount());
      }
      landmarksEqual += ours.landmarkCount() == fd.landmarkCount() ? 1 : 0;
    }
    System.out.print(table);
    assertEquals(List.of(), failures, () -> table.toString());
    assertTrue(compared >= 20, "at least 20 tasks compared, not " + compared);
    assertTrue(3 * ffEqual >= 2 * compared, "h_FF equal on " + ffEqual + " of " + compared + "\n" + table);
    assertTrue(landmarksEqual >= LANDMARKS_EQUAL * compared,
        "landmark counts equal on " + landmarksEqual + " of " + compared + "\n" + table);
  }

  private FdValues fastDownward(Path driver, Path domain, Path problem) throws IOException, InterruptedException {
    List<String> command = new ArrayList<>();
    if (driver.toString().endsWith(".py")) {
      command.add("python3");
    }
    command.addAll(List.of(driver.toString(), "--sas-file", work.resolve("output.sas").toString(),
        domain.toString(), problem.toString(), "--search", SEARCH));
    Path log = work.resolve("fd.log");
    Process process = new ProcessBuilder(command).directory(work.toFile()).redirectErrorStream(true)
        .redirectOutput(log.toFile()).start();
    if (!process.waitFor(120, TimeUnit.SECONDS)) {
      process.descendants().forEach(ProcessHandle::destroyForcibly);
      process.destroyForcibly();
      throw new AssertionError("Fast Downward did not answer within 120 s on " + problem);
    }
    String out = Files.readString(log, StandardCharsets.UTF_8);
    return new FdValues(initial(out, "add"), initial(out, "hmax"), initial(out, "ff"),
        initial(out, "landmark_sum_heuristic"), count(out, "Translator axioms: (\\d+)"),
        count(out, "(\\d+) propositions removed"));
  }

  private static double initial(String out, String evaluator) {
    Matcher m = Pattern.compile("Initial heuristic value for " + Pattern.quote(evaluator) + ": (\\d+)").matcher(out);
    if (!m.find()) {
      throw new AssertionError("Fast Downward printed no initial value for " + evaluator + ":\n" + out);
    }
    return Double.parseDouble(m.group(1));
  }

  private static int count(String out, String regex) {
    Matcher m = Pattern.compile(regex).matcher(out);
    return m.find() ? Integer.parseInt(m.group(1)) : 0;
  }
}
