package org.pddls.cli;

import org.pddls.core.diag.InputException;
import picocli.CommandLine;

/**
 * The exit codes of every {@code pddls} command, present and future. Scripts depend on them: change none.
 */
public final class ExitCodes {

  public static final int OK = 0;
  /** A bug or an unexpected failure of the machine: the only case that may show a stack trace. */
  public static final int INTERNAL_ERROR = 1;
  /** Bad input or bad usage: the user can fix it; diagnostics say how. */
  public static final int BAD_INPUT = 2;
  /** The input is fine but no plan exists or none was found within the limits. */
  public static final int NO_PLAN = 3;

  private ExitCodes() {}

  /** Picocli's mapping for exceptions that reach it. */
  public static final CommandLine.IExitCodeExceptionMapper MAPPER =
      e -> e instanceof InputException || e instanceof CommandLine.ParameterException
          ? BAD_INPUT
          : INTERNAL_ERROR;
}
