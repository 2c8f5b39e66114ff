package org.pddls.planner.external;

import java.nio.file.Path;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.Planner;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.PlanningResult.NoPlanReason;
import org.pddls.planner.external.internal.CommandOutcome;
import org.pddls.planner.external.internal.ExternalRun;
import org.pddls.planner.external.internal.PlanReader;
import org.pddls.planner.external.internal.ProcessOutcome;
import org.pddls.planner.external.internal.SettingChecks;
import org.pddls.planner.external.internal.Workspace;

/**
 * Any planner, given as a {@link CommandTemplate} such as {@code ff -o {domain} -f {problem}}. It runs
 * without a shell in a fresh temporary directory (its working directory, deleted afterwards), with a
 * wall-clock limit that kills its whole process tree. Immutable and thread-safe. A program given by a
 * relative path ({@code ./plan.sh}) is resolved against the current directory; relative paths among
 * the arguments are relative to the temporary directory, so pass absolute ones.
 *
 * <p>How its outcome is read:
 * <ul>
 *   <li>killed at the time limit: {@code NoPlan(TIME_LIMIT)};
 *   <li>an exit code mapped with {@link Builder#exitCode(int, NoPlanReason)}: {@code NoPlan} for that
 *       reason (planners do not agree on codes, so none is mapped by default);
 *   <li>any other non-zero exit code: a {@link org.pddls.planner.PlanningException} with the end of the
 *       output;
 *   <li>exit 0, with {@code {plan}} in the template: the plan in that file (or, for anytime planners
 *       that write {@code FILE.1}, {@code FILE.2}, ..., the highest-numbered one); no file at all gives
 *       {@code NoPlan(INCOMPLETE)};
 *   <li>exit 0, without {@code {plan}}: the plan is read from stdout, taking every line that is a step
 *       ({@code (action arg...)}, optionally numbered {@code 0:} or timed {@code [1.0]}) and the
 *       {@code ; cost = N} comment and ignoring all other lines; no step line gives
 *       {@code NoPlan(INCOMPLETE)} (print {@code ; cost = 0} to report an empty plan).
 * </ul>
 * Every plan is then validated against the task; an invalid one, or more output than
 * {@link Builder#maxOutputBytes} (default {@value ExternalSettings#DEFAULT_MAX_OUTPUT_BYTES} bytes), is a
 * {@link org.pddls.planner.PlanningException} naming the planner (and the first bad step).
 */
public final class CommandPlanner implements Planner {

  public static final String DEFAULT_NAME = "command";
  public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(60);
  static final String PLAN_FILE = "plan.txt";

  private final String name;
  private final CommandTemplate template;
  private final Duration timeout;
  private final Map<Integer, NoPlanReason> exitCodes;
  private final Path temporaryDirectory;
  private final long maxOutputBytes;

  private CommandPlanner(Builder builder) {
    this.name = builder.name;
    this.template = builder.template;
    this.timeout = builder.timeout;
    this.exitCodes = Map.copyOf(builder.exitCodes);
    this.temporaryDirectory = builder.temporaryDirectory;
    this.maxOutputBytes = builder.maxOutputBytes;
  }

  public static Builder builder(CommandTemplate template) {
    return new Builder(template);
  }

  /** Shorthand for {@code builder(CommandTemplate.parse(template))}. */
  public static Builder builder(String template) {
    return new Builder(CommandTemplate.parse(template));
  }

  public Builder toBuilder() {
    Builder builder = new Builder(template).name(name).timeout(timeout).temporaryDirectory(temporaryDirectory)
        .maxOutputBytes(maxOutputBytes);
    builder.exitCodes.putAll(exitCodes);
    return builder;
  }

  @Override
  public String name() {
    return name;
  }

  public CommandTemplate template() {
    return template;
  }

  public Duration timeout() {
    return timeout;
  }

  /** The most bytes read back from the command: its plan files, or its stdout when the plan is there. */
  public long maxOutputBytes() {
    return maxOutputBytes;
  }

  /** The exit codes that mean "no plan", with the reason each gives. */
  public Map<Integer, NoPlanReason> exitCodes() {
    return exitCodes;
  }

  @Override
  public PlanningResult plan(Domain domain, Problem problem) {
    ExternalRun.Adapter adapter = new ExternalRun.Adapter() {
      @Override
      public String program() {
        return "planner '" + name + "'";
      }

      @Override
      public String installHint() {
        return "check the planner command: " + template;
      }

      @Override
      public List<String> command(Workspace workspace) {
        List<String> command = new java.util.ArrayList<>(template.expand(workspace.file("domain.pddl"),
            workspace.file("problem.pddl"), workspace.file(PLAN_FILE)));
        command.set(0, SettingChecks.program(command.get(0)));
        return command;
      }

      @Override
      public boolean read(String fileName) {
        return template.writesPlanFile() ? fileName.startsWith(PLAN_FILE) : fileName.equals("stdout.txt");
      }

      @Override
      public PlanningResult interpret(ProcessOutcome outcome, Workspace workspace, PlanReader reader) {
        Path planFile = template.writesPlanFile() ? workspace.file(PLAN_FILE) : null;
        return CommandOutcome.interpret(outcome, planFile, reader, program(), timeout, exitCodes);
      }
    };
    return ExternalRun.run(adapter, domain, problem, timeout, temporaryDirectory, maxOutputBytes);
  }

  @Override
  public String toString() {
    return name + ": " + template;
  }

  /** Builds a {@link CommandPlanner}; defaults: name {@value #DEFAULT_NAME}, 60 s. Not thread-safe. */
  public static final class Builder {
    private final CommandTemplate template;
    private String name = DEFAULT_NAME;
    private Duration timeout = DEFAULT_TIMEOUT;
    private final Map<Integer, NoPlanReason> exitCodes = new LinkedHashMap<>();
    private Path temporaryDirectory;
    private long maxOutputBytes = ExternalSettings.DEFAULT_MAX_OUTPUT_BYTES;

    private Builder(CommandTemplate template) {
      this.template = Objects.requireNonNull(template, "template");
    }

    /** The planner's name in reports and messages. */
    public Builder name(String name) {
      if (name == null || name.isBlank()) {
        throw new IllegalArgumentException("the planner name must not be blank");
      }
      this.name = name;
      return this;
    }

    public Builder timeout(Duration timeout) {
      this.timeout = SettingChecks.positive(timeout);
      return this;
    }

    /** Exit code {@code code} means no plan for {@code reason}; 0 always means success. */
    public Builder exitCode(int code, NoPlanReason reason) {
      if (code == 0) {
        throw new IllegalArgumentException("exit code 0 means success and cannot be mapped to " + reason);
      }
      exitCodes.put(code, Objects.requireNonNull(reason, "reason"));
      return this;
    }

    /** Maps several exit codes, e.g. {@code Map.of(10, UNSOLVABLE, 23, TIME_LIMIT)}. */
    public Builder exitCodes(Map<Integer, NoPlanReason> codes) {
      codes.forEach(this::exitCode);
      return this;
    }

    /** Where the per-call temporary directories go; null for the system's temp directory. */
    public Builder temporaryDirectory(Path directory) {
      this.temporaryDirectory = directory;
      return this;
    }

    /** The most bytes read back from the command (its plans); beyond it the run is stopped and fails. */
    public Builder maxOutputBytes(long bytes) {
      if (bytes < 1) {
        throw new IllegalArgumentException("maxOutputBytes must be positive, got " + bytes);
      }
      this.maxOutputBytes = bytes;
      return this;
    }

    public CommandPlanner build() {
      return new CommandPlanner(this);
    }
  }

}
