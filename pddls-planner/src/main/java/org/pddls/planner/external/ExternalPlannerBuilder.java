package org.pddls.planner.external;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Objects;

/**
 * The setters every installed external planner's builder shares, over one {@link ExternalSettings};
 * each builder adds its program's own options. Not thread-safe.
 *
 * @param <B> the concrete builder, returned by every setter for chaining
 */
public abstract class ExternalPlannerBuilder<B extends ExternalPlannerBuilder<B>> {

  ExternalSettings settings = ExternalSettings.DEFAULT;

  ExternalPlannerBuilder() {}

  abstract B self();

  /** Replaces all shared settings at once. */
  public B settings(ExternalSettings settings) {
    this.settings = Objects.requireNonNull(settings, "settings");
    return self();
  }

  public ExternalSettings settings() {
    return settings;
  }

  /** The Python interpreter asked where pip installed the planner; null for {@code $PDDLS_PYTHON} or python3. */
  public B python(Path python) {
    settings = settings.withPython(python);
    return self();
  }

  /** More options for the planner (where they go: see the planner's builder). */
  public B extraArguments(List<String> arguments) {
    settings = settings.withExtraArguments(arguments);
    return self();
  }

  /** Wall-clock limit of one call; the process tree is killed when it passes. */
  public B timeout(Duration timeout) {
    settings = settings.withTimeout(timeout);
    return self();
  }

  /** Where the per-call temporary directories go; null for the system's temp directory. */
  public B temporaryDirectory(Path directory) {
    settings = settings.withTemporaryDirectory(directory);
    return self();
  }

  /** The most bytes read back from the planner (its plans); beyond it the run is stopped and fails. */
  public B maxOutputBytes(long bytes) {
    settings = settings.withMaxOutputBytes(bytes);
    return self();
  }

  B program(Path program) {
    settings = settings.withProgram(program);
    return self();
  }
}
