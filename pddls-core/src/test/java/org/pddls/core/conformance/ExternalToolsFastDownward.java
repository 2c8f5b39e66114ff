package org.pddls.core.conformance;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.pddls.core.testing.ExternalTools;
import org.pddls.core.testing.ExternalToolsRun;

/**
 * Fast Downward's translator ({@code fast-downward.py --translate DOMAIN PROBLEM}) and the size of the
 * task it grounded. The driver exits 0 on success and with its translator's code otherwise (31 for input
 * it cannot parse); the log ends with lines such as {@code Translator facts: 217} and {@code Translator
 * operators: 39319}, which are what two equivalent inputs must agree on.
 */
final class ExternalToolsFastDownward {

  /** The manifest categories the translator supports (no numeric fluents, durative actions, preferences). */
  static final Set<String> SUPPORTED_CATEGORIES =
      Set.of("strips", "typing", "action-costs", "negative-preconditions", "adl", "derived-predicates");

  private static final Pattern FACTS = Pattern.compile("(?m)^Translator facts: (\\d+)\\s*$");
  private static final Pattern OPERATORS = Pattern.compile("(?m)^Translator operators: (\\d+)\\s*$");
  private static final Pattern AXIOMS = Pattern.compile("(?m)^Translator axioms: (\\d+)\\s*$");

  /** The grounded task's size; axioms are compared too, since derived predicates become axioms. */
  record Counts(long facts, long operators, long axioms) {
    @Override
    public String toString() {
      return facts + " facts, " + operators + " operators, " + axioms + " axioms";
    }
  }

  /**
   * The counts, or empty with {@link #failure} saying why the translator gave none.
   *
   * @param operatorNames the grounded operators' names from output.sas ({@code action arg ...}), sorted: a
   *     writer that swapped parameters could leave the counts alone but not the names
   */
  record Result(Optional<Counts> counts, List<String> operatorNames, String failure, Duration elapsed) {
    static Result failed(String why, Duration elapsed) {
      return new Result(Optional.empty(), List.of(), why, elapsed);
    }
  }

  private ExternalToolsFastDownward() {}

  /** Translates in {@code workDir} (the translator writes output.sas there) within {@code timeout}. */
  static Result translate(Path driver, Path domain, Path problem, Path workDir, Duration timeout)
      throws IOException {
    List<String> command =
        List.of(ExternalTools.python(), driver.toString(), "--translate", domain.toString(), problem.toString());
    ExternalToolsRun run = ExternalToolsRun.run(command, workDir, timeout);
    if (run.timedOut()) {
      return Result.failed("timed out after " + timeout.toSeconds() + " s", run.elapsed());
    }
    String log = run.output();
    Optional<Long> facts = number(FACTS, log);
    Optional<Long> operators = number(OPERATORS, log);
    if (run.exitCode() != 0 || facts.isEmpty() || operators.isEmpty()) {
      return Result.failed("exit code " + run.exitCode() + ":\n" + run.tail(8), run.elapsed());
    }
    Counts counts = new Counts(facts.get(), operators.get(), number(AXIOMS, log).orElse(0L));
    return new Result(Optional.of(counts), operatorNames(workDir.resolve("output.sas")), "", run.elapsed());
  }

  /** In the SAS+ file each operator block starts with {@code begin_operator}, then the name line. */
  private static List<String> operatorNames(Path sas) throws IOException {
    List<String> names = new ArrayList<>();
    if (!Files.isRegularFile(sas)) {
      return names;
    }
    try (BufferedReader in = Files.newBufferedReader(sas, StandardCharsets.UTF_8)) {
      for (String line = in.readLine(); line != null; line = in.readLine()) {
        if (line.equals("begin_operator")) {
          String name = in.readLine();
          names.add(name == null ? "" : name.trim());
        }
      }
    }
    Collections.sort(names);
    return names;
  }

  private static Optional<Long> number(Pattern pattern, String log) {
    Matcher m = pattern.matcher(log);
    return m.find() ? Optional.of(Long.parseLong(m.group(1))) : Optional.empty();
  }
}
