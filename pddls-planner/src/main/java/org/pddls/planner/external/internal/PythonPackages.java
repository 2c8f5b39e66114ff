package org.pddls.planner.external.internal;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import org.pddls.planner.PlanningException;

/**
 * Finds where pip installed a Python package by asking the interpreter's {@code importlib} for the
 * package's spec. Finding a spec does not run the package's {@code __init__}, which matters: the
 * {@code up_*} packages import {@code unified_planning} there, which need not be installed.
 */
public final class PythonPackages {

  public static final String PYTHON_VARIABLE = "PDDLS_PYTHON";
  private static final Duration QUERY_TIMEOUT = Duration.ofSeconds(30);
  private static final String QUERY = "import importlib.util, sys\n"
      + "s = importlib.util.find_spec(sys.argv[1])\n"
      + "print(s.submodule_search_locations[0] if s and s.submodule_search_locations else '')\n";

  private PythonPackages() {}

  /** The interpreter to use: {@code python} if given, else {@code $PDDLS_PYTHON}, else {@code python3}. */
  public static String interpreter(Path python) {
    if (python != null) {
      return python.toAbsolutePath().toString();
    }
    String variable = System.getenv(PYTHON_VARIABLE);
    return variable == null || variable.isBlank() ? "python3" : SettingChecks.program(variable);
  }

  /**
   * The directory of package {@code module}, or empty when the interpreter does not know it or cannot be
   * started at all (then there is nothing pip installed either).
   */
  public static Optional<Path> packageDirectory(String python, String module) {
    try (Workspace workspace = Workspace.create(null)) {
      ProcessOutcome outcome;
      try {
        outcome = ProcessRunner.run(List.of(python, "-c", QUERY, module), workspace.directory(), QUERY_TIMEOUT,
            "Python", "");
      } catch (PlanningException e) {
        return Optional.empty();
      }
      if (outcome.timedOut() || outcome.exitCode() != 0) {
        return Optional.empty();
      }
      String answer = OutputTail.read(outcome.stdout()).strip();
      if (answer.isEmpty()) {
        return Optional.empty();
      }
      Path directory = Path.of(answer);
      return Files.isDirectory(directory) ? Optional.of(directory) : Optional.empty();
    }
  }
}
