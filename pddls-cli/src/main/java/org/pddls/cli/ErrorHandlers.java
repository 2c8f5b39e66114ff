package org.pddls.cli;

import java.io.PrintWriter;
import picocli.CommandLine;
import picocli.CommandLine.IExecutionExceptionHandler;
import picocli.CommandLine.IParameterExceptionHandler;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ParseResult;

/** How the command line turns failures that escape a command into output and exit codes. */
final class ErrorHandlers {

  private ErrorHandlers() {}

  /** Usage errors: the message, the synopsis, and where to read more; exit 2. */
  static IParameterExceptionHandler usage() {
    return (ParameterException e, String[] args) -> {
      CommandLine cmd = e.getCommandLine();
      PrintWriter err = cmd.getErr();
      err.println(cmd.getCommandSpec().qualifiedName() + ": error: " + e.getMessage());
      err.print("Usage: " + cmd.getHelp().synopsis(0));
      err.println("Try '" + cmd.getCommandSpec().qualifiedName() + " --help' for more information.");
      err.flush();
      return ExitCodes.BAD_INPUT;
    };
  }

  /**
   * Exceptions thrown by a command. Commands catch bad input themselves ({@link CliCommand}); what reaches
   * here is a bug: one line, and the stack trace only when debugging was asked for.
   */
  static IExecutionExceptionHandler internalError(boolean debugFromEnvironment) {
    return (Exception e, CommandLine cmd, ParseResult parsed) -> {
      int code = ExitCodes.MAPPER.getExitCode(e);
      PrintWriter err = cmd.getErr();
      if (code == ExitCodes.BAD_INPUT) {
        err.println(e.getMessage());
      } else if (e instanceof JvmFailure) {
        err.println("internal error: " + e.getMessage());
        if (debugFromEnvironment || debugRequested(parsed)) {
          e.getCause().printStackTrace(err);
        }
      } else {
        err.println("internal error: " + oneLine(e));
        if (debugFromEnvironment || debugRequested(parsed)) {
          e.printStackTrace(err);
        } else {
          err.println("(run with --debug or PDDLS_DEBUG=1 for the stack trace)");
        }
      }
      err.flush();
      return code;
    };
  }

  private static boolean debugRequested(ParseResult parsed) {
    for (ParseResult p = parsed; p != null; p = p.subcommand()) {
      if (p.hasMatchedOption("--debug")) {
        return true;
      }
    }
    return false;
  }

  private static String oneLine(Throwable e) {
    String message = e.getMessage() == null ? null : Reporter.abbreviateWords(e.getMessage());
    String text = message == null ? e.getClass().getName() : e.getClass().getSimpleName() + ": " + message;
    return text.replace('\n', ' ');
  }
}
