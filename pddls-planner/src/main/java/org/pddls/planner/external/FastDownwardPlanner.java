package org.pddls.planner.external;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.external.internal.ExternalRun;
import org.pddls.planner.external.internal.FastDownwardOutcome;
import org.pddls.planner.external.internal.PlanReader;
import org.pddls.planner.external.internal.ProcessOutcome;
import org.pddls.planner.external.internal.PythonPackages;
import org.pddls.planner.external.internal.SettingChecks;
import org.pddls.planner.external.internal.Workspace;

/**
 * Fast Downward (<a href="https://www.fast-downward.org">fast-downward.org</a>), run as a separate
 * process on the plain PDDL task. Immutable and thread-safe; build one with {@link #builder()}.
 *
 * <p>The driver script is found, in this order: {@link Builder#executable(Path)} (the CLI's
 * {@code --planner-path}); the environment variable {@value #PATH_VARIABLE}; the
 * {@code up_fast_downward/downward/fast-downward.py} that {@code pip install up-fast-downward}
 * installs, looked up with the Python interpreter ({@value PythonPackages#PYTHON_VARIABLE}, else
 * {@code python3}). A {@code .py} script runs with that interpreter; anything else (a build's
 * {@code fast-downward} wrapper, a container image) runs directly.
 *
 * <p>Exit codes map as the driver defines them: plan (0-3) to {@link PlanningResult.Solved};
 * unsolvable (10, 11) to {@code UNSOLVABLE}; incomplete (12, 13) to {@code INCOMPLETE}; out of memory
 * (20, 22, 24) to {@code MEMORY_LIMIT}; out of time (21, 23) to {@code TIME_LIMIT}; errors (30-37) to a
 * {@link PlanningException} carrying the end of the planner's output. The whole process tree is killed
 * at {@link #timeout()} ({@code TIME_LIMIT}, unless an anytime configuration had written a plan, which
 * is then returned). Anytime configurations write {@code sas_plan.1}, {@code sas_plan.2}, ...: the last
 * is returned.
 */
public final class FastDownwardPlanner extends InstalledPlanner {

  public static final String NAME = "fast-downward";
  public static final String PATH_VARIABLE = "PDDLS_FAST_DOWNWARD";
  public static final String DEFAULT_ALIAS = "lama-first";
  public static final String OPTIMAL_ALIAS = "seq-opt-lmcut";
  public static final Duration DEFAULT_TIMEOUT = ExternalSettings.DEFAULT_TIMEOUT;
  static final String INSTALL_HINT = "install it with 'pip install up-fast-downward', or give the path of"
      + " fast-downward.py with --planner-path or the environment variable " + PATH_VARIABLE;

  private final String alias;
  private final List<String> searchOptions;

  private FastDownwardPlanner(Builder builder) {
    super(builder.settings, PATH_VARIABLE, "up_fast_downward", "downward", "fast-downward.py");
    this.alias = builder.alias;
    this.searchOptions = builder.searchOptions;
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    Builder builder = new Builder().settings(settings);
    builder.alias = alias;
    builder.searchOptions = searchOptions;
    return builder;
  }

  @Override
  public String name() {
    return NAME;
  }

  /** The explicit driver path, if one was set. */
  public Optional<Path> executable() {
    return settings.programPath();
  }

  /** The {@code --alias}, or empty when {@link #searchOptions()} configure the search instead. */
  public Optional<String> alias() {
    return Optional.ofNullable(alias);
  }

  /** Component options after the input files (e.g. {@code --search astar(lmcut())}); empty with an alias. */
  public List<String> searchOptions() {
    return searchOptions;
  }

  @Override
  public PlanningResult plan(Domain domain, Problem problem) {
    String interpreter = PythonPackages.interpreter(settings.python());
    Path driver = located("Fast Downward", "up_fast_downward", INSTALL_HINT);
    ExternalRun.Adapter adapter = new ExternalRun.Adapter() {
      @Override
      public String program() {
        return FastDownwardOutcome.PROGRAM;
      }

      @Override
      public String installHint() {
        return driver.toString().endsWith(".py")
            ? "install Python 3 or set " + PythonPackages.PYTHON_VARIABLE + " to the interpreter"
            : "check that " + driver + " is executable";
      }

      @Override
      public List<String> command(Workspace workspace) {
        return command(interpreter, driver, workspace.file("domain.pddl"), workspace.file("problem.pddl"));
      }

      private List<String> command(String interpreter, Path driver, Path domainFile, Path problemFile) {
        List<String> command = new ArrayList<>();
        if (driver.toString().endsWith(".py")) {
          command.add(interpreter);
        }
        command.add(driver.toString());
        command.addAll(settings.extraArguments());
        if (alias != null) {
          command.add("--alias");
          command.add(alias);
        }
        command.add(domainFile.toString());
        command.add(problemFile.toString());
        command.addAll(searchOptions);
        return command;
      }

      @Override
      public boolean read(String fileName) {
        return fileName.startsWith(FastDownwardOutcome.PLAN_FILE);
      }

      @Override
      public PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader) {
        return FastDownwardOutcome.interpret(outcome, workspace, reader, settings.timeout());
      }
    };
    return run(adapter, domain, problem);
  }

  @Override
  public String toString() {
    return NAME + (alias != null ? " --alias " + alias : " " + String.join(" ", searchOptions));
  }

  /** Builds a {@link FastDownwardPlanner}; defaults: {@value #DEFAULT_ALIAS}, 60 s. Not thread-safe. */
  public static final class Builder extends ExternalPlannerBuilder<Builder> {
    private String alias = DEFAULT_ALIAS;
    private List<String> searchOptions = List.of();

    private Builder() {}

    @Override
    Builder self() {
      return this;
    }

    /** The driver ({@code fast-downward.py} or an executable wrapper); null to locate it. */
    public Builder executable(Path executable) {
      return program(executable);
    }

    /** Runs {@code --alias alias} (see {@code fast-downward.py --show-aliases}); clears search options. */
    public Builder alias(String alias) {
      if (alias == null || alias.isBlank()) {
        throw new IllegalArgumentException("the alias must not be blank");
      }
      this.alias = alias;
      this.searchOptions = List.of();
      return this;
    }

    /** True: the optimal {@value #OPTIMAL_ALIAS}; false: the default {@value #DEFAULT_ALIAS}. */
    public Builder optimal(boolean optimal) {
      return alias(optimal ? OPTIMAL_ALIAS : DEFAULT_ALIAS);
    }

    /**
     * Configures the search with component options, passed after the input files, e.g.
     * {@code List.of("--search", "astar(lmcut())")}; clears the alias. (Driver options, passed before
     * the input files, are {@link #extraArguments}.)
     */
    public Builder searchOptions(List<String> options) {
      List<String> copy = SettingChecks.arguments(options, "the search options");
      if (copy.isEmpty()) {
        throw new IllegalArgumentException("the search options must not be empty; use alias(...) instead");
      }
      this.searchOptions = copy;
      this.alias = null;
      return this;
    }

    public FastDownwardPlanner build() {
      return new FastDownwardPlanner(this);
    }
  }
}
