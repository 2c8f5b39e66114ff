package org.pddls.cli;

import java.time.Duration;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;

/**
 * The reasoning stack's timeouts ({@code reasoning-timeout}, {@code cp-timeout}) as the command's own: placed
 * at the option that sets the time, with a hint naming it. Other diagnostics pass unchanged.
 */
final class TimeoutReports implements ErrorHandler {

  private final Reporter reporter;
  private final String option;
  private final Duration limit;

  TimeoutReports(Reporter reporter, String option, Duration limit) {
    this.reporter = reporter;
    this.option = option;
    this.limit = limit;
  }

  @Override
  public void report(Diagnostic d) {
    reporter.report(isTimeout(d) ? atOption(d) : d);
  }

  /** Every diagnostic of {@code e} not yet printed, timeouts at the option. */
  void report(InputException e) {
    if (e.diagnostics().isEmpty()) {
      reporter.report(e);
    }
    e.diagnostics().forEach(this::report);
  }

  private static boolean isTimeout(Diagnostic d) {
    return d.code().equals("reasoning-timeout") || d.code().equals("cp-timeout");
  }

  private Diagnostic atOption(Diagnostic d) {
    String hint = d.code().equals("cp-timeout")
        ? "raise " + option + " (now " + Seconds.describe(limit) + ") or simplify the rule"
        : "raise " + option + " (now " + Seconds.describe(limit) + ") or simplify the knowledge";
    return new Diagnostic(d.severity(), new SourceSpan(option, 0, 0, 0, 0), d.code(), d.message(), hint);
  }
}
