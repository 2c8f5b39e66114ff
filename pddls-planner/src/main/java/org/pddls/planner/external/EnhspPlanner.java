package org.pddls.planner.external;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.Planner;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.external.internal.EnhspOutcome;
import org.pddls.planner.external.internal.ExternalRun;
import org.pddls.planner.external.internal.Installation;
import org.pddls.planner.external.internal.Memo;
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
public final class EnhspPlanner implements Planner {

  public static final String NAME = "enhsp";
  public static final String JAR_VARIABLE = "PDDLS_ENHSP";
  /** Greedy best-first search with h_add, as up-enhsp runs it by default. */
  public static final List<String> DEFAULT_SEARCH = List.of("-h", "hadd", "-s", "gbfs");
  /** A* with the admissible numeric h_max with redundant constraints, as up-enhsp's optimal engine. */
  public static final List<String> OPTIMAL_SEARCH = List.of("-s", "WAStar", "-h", "hrmax");
  public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(60);
  static final String INSTALL_HINT = "install it with 'pip install up-enhsp' (it needs Java 17+), or give the path"
      + " of enhsp.jar with --planner-path or the environment variable " + JAR_VARIABLE;

  private final Path jar;
  private final Path java;
  private final Path python;
  private final List<String> jvmArguments;
  private final List<String> search;
  private final List<String> extraArguments;
  private final Duration timeout;
  private final Path temporaryDirectory;
  private final Memo<Optional<Installation>> installation;

  private EnhspPlanner(Builder builder) {
    this.jar = builder.jar;
    this.java = builder.java;
    this.python = builder.python;
    this.jvmArguments = builder.jvmArguments;
    this.search = builder.search;
    this.extraArguments = builder.extraArguments;
    this.timeout = builder.timeout;
    this.temporaryDirectory = builder.temporaryDirectory;
    this.installation = new Memo<>(() -> Installation.locate(jar, JAR_VARIABLE,
        () -> PythonPackages.packageDirectory(PythonPackages.interpreter(python), "up_enhsp")
            .map(directory -> directory.resolve("ENHSP").resolve("enhsp.jar"))));
  }

  public static Builder builder() {
    return new Builder();
  }

  public Builder toBuilder() {
    Builder builder = new Builder();
    builder.jar = jar;
    builder.java = java;
    builder.python = python;
    builder.jvmArguments = jvmArguments;
    builder.search = search;
    builder.extraArguments = extraArguments;
    builder.timeout = timeout;
    builder.temporaryDirectory = temporaryDirectory;
    return builder;
  }

  @Override
  public String name() {
    return NAME;
  }

  public Optional<Path> jar() {
    return Optional.ofNullable(jar);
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

  public List<String> extraArguments() {
    return extraArguments;
  }

  public Duration timeout() {
    return timeout;
  }

  /**
   * The jar this planner would run, or empty when ENHSP is not installed.
   *
   * @throws PlanningException when the explicit path or {@value #JAR_VARIABLE} names a missing file
   */
  public Optional<Path> locate() {
    return installation.get().map(Installation::path);
  }

  @Override
  public PlanningResult plan(Domain domain, Problem problem) {
    String interpreter = PythonPackages.interpreter(python);
    Path enhsp = locate().orElseThrow(() -> new PlanningException("ENHSP is not installed (" + interpreter
        + " found no up_enhsp; " + PythonPackages.PYTHON_VARIABLE + " selects another Python): "
        + INSTALL_HINT));
    Path launcher = java();
    boolean incompleteSearch = helpfulActions(search) || helpfulActions(extraArguments);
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
        command.addAll(extraArguments);
        return command;
      }

      @Override
      public PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader) {
        return EnhspOutcome.interpret(outcome, workspace, reader, timeout, incompleteSearch);
      }
    };
    return ExternalRun.run(adapter, domain, problem, timeout, temporaryDirectory);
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
  public static final class Builder {
    private Path jar;
    private Path java;
    private Path python;
    private List<String> jvmArguments = List.of();
    private List<String> search = DEFAULT_SEARCH;
    private List<String> extraArguments = List.of();
    private Duration timeout = DEFAULT_TIMEOUT;
    private Path temporaryDirectory;

    private Builder() {}

    /** ENHSP's jar; null to locate it. */
    public Builder jar(Path jar) {
      this.jar = jar;
      return this;
    }

    /** The {@code java} launcher; null for the running JVM's. */
    public Builder java(Path java) {
      this.java = java;
      return this;
    }

    /** The Python interpreter asked where up-enhsp is; null for {@code $PDDLS_PYTHON} or python3. */
    public Builder python(Path python) {
      this.python = python;
      return this;
    }

    /** JVM options before {@code -jar}, e.g. {@code -Xmx4g}. */
    public Builder jvmArguments(List<String> arguments) {
      this.jvmArguments = SettingChecks.arguments(arguments, "the JVM arguments");
      return this;
    }

    /** ENHSP's search options, e.g. {@code List.of("-h", "hmrp", "-s", "gbfs", "-ha", "true")}. */
    public Builder search(List<String> options) {
      this.search = SettingChecks.arguments(options, "the search options");
      return this;
    }

    /** True: {@link #OPTIMAL_SEARCH}; false: {@link #DEFAULT_SEARCH}. */
    public Builder optimal(boolean optimal) {
      return search(optimal ? OPTIMAL_SEARCH : DEFAULT_SEARCH);
    }

    /** More ENHSP options, after the search options. */
    public Builder extraArguments(List<String> arguments) {
      this.extraArguments = SettingChecks.arguments(arguments, "the extra arguments");
      return this;
    }

    /** Wall-clock limit of one call; the JVM is killed when it passes. */
    public Builder timeout(Duration timeout) {
      this.timeout = SettingChecks.positive(timeout);
      return this;
    }

    /** Where the per-call temporary directories go; null for the system's temp directory. */
    public Builder temporaryDirectory(Path directory) {
      this.temporaryDirectory = directory;
      return this;
    }

    public EnhspPlanner build() {
      return new EnhspPlanner(this);
    }
  }
}
