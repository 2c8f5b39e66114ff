package org.pddls.planner.external;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.pddls.planner.external.internal.SettingChecks;

/**
 * The settings every installed external planner shares (Fast Downward, ENHSP): where its program is,
 * the Python interpreter asked where pip installed it, extra arguments, the wall-clock limit, where the
 * per-call temporary directories go, and the most output read back from the planner. Immutable; built
 * through {@link ExternalPlannerBuilder}.
 *
 * @param program the planner's program (Fast Downward's driver, ENHSP's jar), or null to locate it
 * @param python the interpreter for pip lookups and {@code .py} drivers, or null for
 *     {@code $PDDLS_PYTHON}, else {@code python3}
 * @param extraArguments more planner options (where each adapter says)
 * @param timeout the wall-clock limit of one call; the process tree is killed when it passes
 * @param temporaryDirectory where the per-call directories go, or null for the system's
 * @param maxOutputBytes the most bytes read back from the planner (its plan files, or the output its
 *     answer is read from); a planner that writes more there is stopped and its answer refused
 */
public record ExternalSettings(Path program, Path python, List<String> extraArguments, Duration timeout,
    Path temporaryDirectory, long maxOutputBytes) {

  public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(60);
  /** 16 MiB: far more than any plan a planner solves in a minute, and readable in well under a second. */
  public static final long DEFAULT_MAX_OUTPUT_BYTES = 16L << 20;
  public static final ExternalSettings DEFAULT =
      new ExternalSettings(null, null, List.of(), DEFAULT_TIMEOUT, null, DEFAULT_MAX_OUTPUT_BYTES);

  public ExternalSettings {
    extraArguments = SettingChecks.arguments(Objects.requireNonNull(extraArguments, "extraArguments"),
        "the extra arguments");
    SettingChecks.positive(timeout);
    if (maxOutputBytes < 1) {
      throw new IllegalArgumentException("maxOutputBytes must be positive, got " + maxOutputBytes);
    }
  }

  public Optional<Path> programPath() {
    return Optional.ofNullable(program);
  }

  public Optional<Path> pythonPath() {
    return Optional.ofNullable(python);
  }

  ExternalSettings withProgram(Path value) {
    return new ExternalSettings(value, python, extraArguments, timeout, temporaryDirectory, maxOutputBytes);
  }

  ExternalSettings withPython(Path value) {
    return new ExternalSettings(program, value, extraArguments, timeout, temporaryDirectory, maxOutputBytes);
  }

  ExternalSettings withExtraArguments(List<String> value) {
    return new ExternalSettings(program, python, value, timeout, temporaryDirectory, maxOutputBytes);
  }

  ExternalSettings withTimeout(Duration value) {
    return new ExternalSettings(program, python, extraArguments, value, temporaryDirectory, maxOutputBytes);
  }

  ExternalSettings withTemporaryDirectory(Path value) {
    return new ExternalSettings(program, python, extraArguments, timeout, value, maxOutputBytes);
  }

  ExternalSettings withMaxOutputBytes(long value) {
    return new ExternalSettings(program, python, extraArguments, timeout, temporaryDirectory, value);
  }
}
