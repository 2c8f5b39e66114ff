package org.pddls.planner.external;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.external.internal.EnhspOutcome;
import org.pddls.planner.external.internal.ExternalRun;
import org.pddls.planner.external.internal.PlanReader;
import org.pddls.planner.external.internal.ProcessOutcome;
import org.pddls.planner.external.internal.PythonPackages;
import org.pddls.planner.external.internal.SettingChecks;
import org.pddls.planner.external.internal.Workspace;

/**
 * ENHSP, the numeric planner (<a href="https://sites.google.com/view/enhsp">ENHSP</a>), run as
 * {@code java -jar enhsp.jar} on the plain PDDL task. Immutable and thread-safe; build one with
 * {@link #builder()}.
 *
 * <p>The jar is found, in this order: {@link Builder#jar(Path)} (the CLI's {@code --planner-path}); the
 * environment variable {@value #JAR_VARIABLE}; the {@code up_enhsp/ENHSP/enhsp.jar} that
 * {@code pip install up-enhsp} installs (with its {@code libs/} beside it), looked up with the Python
 * interpreter ({@value PythonPackages#PYTHON_VARIABLE}, else {@code python3}). It runs on the JVM
 * running this code unless {@link Builder#java(Path)} says otherwise; the jar of up-enhsp 0.1.1 needs
 * Java 17.
 *
 * <p>ENHSP exits with 0 whatever happens, so its output is read: "Problem Solved" gives the plan of the
 * {@code -sp} file (cost: its "Metric (Search)"); "Problem unsolvable" and "Unsolvable Problem" give
 * {@code UNSOLVABLE} ({@code INCOMPLETE} when the search uses helpful actions, which prune); an
 * {@code OutOfMemoryError} gives {@code MEMORY_LIMIT}; a logged error or a parse error a
 * {@link PlanningException} with the end of the output. The JVM is killed at {@link #timeout()}
 * ({@code TIME_LIMIT}).
 */
public final class EnhspPlanner extends InstalledPlanner {

  public static final String NAME = "enhsp";
  public static final String JAR_VARIABLE = "PDDLS_ENHSP";
  /** Greedy best-first search with h_add, as up-enhsp runs it by default. */
  public static final List<String> DEFAULT_SEARCH = List.of("-h", "hadd", "-s", "gbfs");
  /** A* with the admissible numeric h_max with redundant constraints, as up-enhsp's optimal engine. */
  public static final List<String> OPTIMAL_SEARCH = List.of("-s", "WAStar", "-h", "hrmax");
  public static final Duration DEFAULT_TIMEOUT = ExternalSettings.DEFAULT_TIMEOUT;
  static final String INSTALL_HINT = "install it with 'pip install up-enhsp' (it needs Java 17+), or give the path"
      + " of enhsp.jar with --planner-path or the environment variable " + JAR_VARIABLE;

  private final Path java;
  private final List<String> jvmArguments;
  private final List<String> search;

  private EnhspPlanner(Builder builder) {
    super(builder.settings, JAR_VARIABLE, "up_enhsp", "ENHSP", "enhsp.jar");
    this.java = builder.java;
    this.jvmArguments = builder.jvmArguments;
    this.search = builder.search;
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    Builder builder = new Builder().settings(settings);
    builder.java = java;
    builder.jvmArguments = jvmArguments;
    builder.search = search;
    return builder;
  }

  @Override
  public String name() {
    return NAME;
  }

  public Optional<Path> jar() {
    return settings.programPath();
  }

  /** The {@code java} launcher: the explicit one, else the running JVM's. */
  public Path java() {
    return java != null ? java : currentJava();
  }

  public List<String> jvmArguments() {
    return jvmArguments;
  }

  /** ENHSP's search options, e.g. {@link #DEFAULT_SEARCH}. */
  public List<String> search() {
    return search;
  }

  @Override
  public PlanningResult plan(Domain domain, Problem problem) {
    Path enhsp = located("ENHSP", "up_enhsp", INSTALL_HINT);
    Path launcher = java();
    boolean incompleteSearch = helpfulActions(search) || helpfulActions(settings.extraArguments());
    ExternalRun.Adapter adapter = new ExternalRun.Adapter() {
      @Override
      public String program() {
        return EnhspOutcome.PROGRAM;
      }

      @Override
      public String installHint() {
        return "ENHSP needs a Java 17+ 'java' launcher";
      }

      @Override
      public List<String> command(Workspace workspace) {
        List<String> command = new ArrayList<>();
        command.add(launcher.toString());
        command.addAll(jvmArguments);
        command.add("-jar");
        command.add(enhsp.toString());
        command.addAll(List.of("-o", workspace.file("domain.pddl").toString(),
            "-f", workspace.file("problem.pddl").toString(),
            "-sp", workspace.file(EnhspOutcome.PLAN_FILE).toString(), "-npm"));
        command.addAll(search);
        command.addAll(settings.extraArguments());
        return command;
      }

      @Override
      public PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader) {
        return EnhspOutcome.interpret(outcome, workspace, reader, settings.timeout(), incompleteSearch);
      }
    };
    return run(adapter, domain, problem);
  }

  private static boolean helpfulActions(List<String> arguments) {
    for (int i = 0; i + 1 < arguments.size(); i++) {
      String option = arguments.get(i);
      if ((option.equals("-ha") || option.equals("--helpful-actions")) && arguments.get(i + 1).equals("true")) {
        return true;
      }
    }
    return false;
  }

  /** The launcher of the running JVM: same version, same vendor, no PATH lookup. */
  static Path currentJava() {
    Optional<String> command = ProcessHandle.current().info().command();
    if (command.isPresent() && Files.isExecutable(Path.of(command.get()))) {
      return Path.of(command.get());
    }
    String executable = System.getProperty("os.name").startsWith("Windows") ? "java.exe" : "java";
    return Path.of(System.getProperty("java.home"), "bin", executable);
  }

  @Override
  public String toString() {
    return NAME + " " + String.join(" ", search);
  }

  /** Builds an {@link EnhspPlanner}; defaults: {@link #DEFAULT_SEARCH}, 60 s. Not thread-safe. */
  public static final class Builder extends ExternalPlannerBuilder<Builder> {
    private Path java;
    private List<String> jvmArguments = List.of();
    private List<String> search = DEFAULT_SEARCH;

    private Builder() {}

    @Override
    Builder self() {
      return this;
    }

    /** ENHSP's jar; null to locate it. */
    public Builder jar(Path jar) {
      return program(jar);
    }

    /** The {@code java} launcher; null for the running JVM's. */
    public Builder java(Path java) {
      this.java = java;
      return this;
    }

    /** JVM options before {@code -jar}, e.g. {@code -Xmx4g}. */
    public Builder jvmArguments(List<String> arguments) {
      this.jvmArguments = SettingChecks.arguments(arguments, "the JVM arguments");
      return this;
    }

    /**
     * ENHSP's search options, e.g. {@code List.of("-h", "hmrp", "-s", "gbfs", "-ha", "true")}; more
     * options, after these, are {@link #extraArguments}.
     */
    public Builder search(List<String> options) {
      this.search = SettingChecks.arguments(options, "the search options");
      return this;
    }

    /** True: {@link #OPTIMAL_SEARCH}; false: {@link #DEFAULT_SEARCH}. */
    public Builder optimal(boolean optimal) {
      return search(optimal ? OPTIMAL_SEARCH : DEFAULT_SEARCH);
    }

    public EnhspPlanner build() {
      return new EnhspPlanner(this);
    }
  }
}
