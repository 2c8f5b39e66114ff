package org.pddls.cli;

import java.io.FileOutputStream;
import java.io.FileDescriptor;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.HelpCommand;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ScopeType;
import picocli.CommandLine.Spec;

/**
 * The {@code pddls} command. Each subcommand is a class of its own; add one to {@code subcommands} and it
 * inherits the exit codes, the error handling and {@code --debug}.
 */
@Command(
    name = "pddls",
    mixinStandardHelpOptions = true,
    versionProvider = VersionProvider.class,
    description = {
      "Linked PDDL: PDDL 3.1 domains and problems whose symbols are bound to IRIs by a (:context ...).",
      "",
      "Exit status of every command: 0 success, 2 bad input or usage, 3 no plan exists or found,"
          + " 1 internal error."
    },
    subcommands = {
      CheckCommand.class, ConvertCommand.class, AskCommand.class, ResolveCommand.class, PlanCommand.class,
      ValidateCommand.class, RepoCommand.class, HelpCommand.class
    },
    footerHeading = "%nExample:%n",
    footer = {
      "  pddls check domain.pddls problem.pddls",
      "  pddls convert domain.pddls --to pddl -o domain.pddl",
      "  pddls resolve --domain domain.pddls --problem problem.pddls --kb knowledge.ttl --out resolved/",
      "  pddls help convert"
    })
public final class PddlsCommand implements Callable<Integer> {

  /** Shows the stack trace of an internal error; so does the environment variable PDDLS_DEBUG=1. */
  @Option(
      names = "--debug",
      scope = ScopeType.INHERIT,
      description = "Print the stack trace of internal errors (also: PDDLS_DEBUG=1).")
  boolean debug;

  @Spec CommandSpec spec;

  @Override
  public Integer call() {
    throw new ParameterException(spec.commandLine(), "no command given");
  }

  public static void main(String[] args) {
    CommandLine cli = commandLine(System.getenv());
    cli.setOut(new PrintWriter(new OutputStreamWriter(new FileOutputStream(FileDescriptor.out), StandardCharsets.UTF_8), true));
    cli.setErr(new PrintWriter(new OutputStreamWriter(new FileOutputStream(FileDescriptor.err), StandardCharsets.UTF_8), true));
    System.exit(cli.execute(args));
  }

  /** The fully configured command line, for {@code main} and for tests that run it in-process. */
  public static CommandLine commandLine(Map<String, String> environment) {
    CommandLine cli = new CommandLine(new PddlsCommand());
    boolean debugFromEnvironment = "1".equals(environment.get("PDDLS_DEBUG"));
    cli.setExitCodeExceptionMapper(ExitCodes.MAPPER);
    cli.setParameterExceptionHandler(ErrorHandlers.usage());
    cli.setExecutionExceptionHandler(ErrorHandlers.internalError(debugFromEnvironment));
    applyExitCodes(cli);
    return cli;
  }

  private static void applyExitCodes(CommandLine cli) {
    cli.getCommandSpec()
        .exitCodeOnSuccess(ExitCodes.OK)
        .exitCodeOnInvalidInput(ExitCodes.BAD_INPUT)
        .exitCodeOnExecutionException(ExitCodes.INTERNAL_ERROR);
    cli.getSubcommands().values().forEach(PddlsCommand::applyExitCodes);
  }
}
