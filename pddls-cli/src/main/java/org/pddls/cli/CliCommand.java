package org.pddls.cli;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.concurrent.Callable;
import org.pddls.core.diag.CallDeadline;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.InputException;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * What every subcommand shares: its streams, a {@link Reporter} for diagnostics, the bound on what it reads
 * ({@code --max-input-size}, checked on every file it is given before anything is read), and the rule that
 * bad input ends in its diagnostics and exit code 2, never in a stack trace. Subcommands implement
 * {@link #run(Reporter)} and return an {@link ExitCodes} value.
 */
abstract class CliCommand implements Callable<Integer> {

  /** The default of {@code --max-input-size}. */
  static final String DEFAULT_MAX_INPUT_SIZE = "256m";

  @Spec CommandSpec spec;

  @Option(names = "--max-input-size", paramLabel = "SIZE", defaultValue = DEFAULT_MAX_INPUT_SIZE,
      converter = ByteSize.class,
      description = "The largest file read (each input, knowledge, plan, catalog and context file):"
          + " bytes, or with k, m, g (default: ${DEFAULT-VALUE}).")
  long maxInputSize = ByteSize.parse(DEFAULT_MAX_INPUT_SIZE);

  private Deadline deadline = Deadline.NONE;

  /** The option that sets the command's deadline ({@code --timeout}), or null for a command without one. */
  protected Duration deadlineOption() {
    return null;
  }

  /**
   * The whole command's deadline, counted from its start; every stage it runs ends by it, those that bound
   * their own work and, through {@link CallDeadline}, those that do not (parsing, checking, naming).
   */
  protected final Deadline deadline() {
    return deadline;
  }

  @Override
  public final Integer call() {
    Duration limit = deadlineOption();
    deadline = limit == null || limit.isNegative() || limit.isZero() ? Deadline.NONE : Deadline.after(limit);
    StartupPreload.awaitJena();
    Reporter reporter = new Reporter(err());
    try {
      InputChecks.of(spec, maxInputSize).checkAll();
      return CallDeadline.within(deadline, () -> run(reporter));
    } catch (InputException e) {
      reporter.report(e);
      return ExitCodes.BAD_INPUT;
    } catch (StackOverflowError | OutOfMemoryError e) {
      throw JvmFailure.of(e);
    } finally {
      reporter.finish();
      out().flush();
      err().flush();
    }
  }

  protected abstract int run(Reporter reporter);

  protected PrintWriter out() {
    return spec.commandLine().getOut();
  }

  protected PrintWriter err() {
    return spec.commandLine().getErr();
  }
}
