package org.pddls.cli;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.pddls.core.diag.InputException;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * What every subcommand shares: its streams, a {@link Reporter} for diagnostics, and the rule that bad
 * input ends in its diagnostics and exit code 2, never in a stack trace. Subcommands implement
 * {@link #run(Reporter)} and return an {@link ExitCodes} value.
 */
abstract class CliCommand implements Callable<Integer> {

  @Spec CommandSpec spec;

  @Override
  public final Integer call() {
    Reporter reporter = new Reporter(err());
    try {
      return run(reporter);
    } catch (InputException e) {
      reporter.report(e);
      return ExitCodes.BAD_INPUT;
    } finally {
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
