package org.pddls.cli;

import java.io.FileOutputStream;
import java.io.FileDescriptor;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.util.List;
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
    footerHeading = "%nExample:%n",
    footer = {
      "  pddls check domain.pddls problem.pddls",
      "  pddls convert domain.pddls --to pddl -o domain.pddl",
      "  pddls resolve --domain domain.pddls --problem problem.pddls --kb knowledge.ttl --out resolved/",
      "  pddls help convert"
    })
public final class PddlsCommand implements Callable<Integer> {

  /**
   * The subcommands, in the order of the usage help ({@code help} last). Added to the command line here rather
   * than in {@code @Command(subcommands)} so that a run of one command builds picocli's model of that command
   * alone: picocli reads every command's annotations by reflection, a measurable part of a short run.
   */
  private static final List<String> SUBCOMMANDS = List.of("check", "convert", "ask", "resolve", "plan", "validate", "repo", "serve", "help");

  // A switch, not a map of constructor references: JDK 25's AOT cache fails to archive a method reference to
  // picocli's HelpCommand (a Java 5 class, which the cache leaves out).
  private static Object subcommand(String name) {
    return switch (name) {
      case "check" -> new CheckCommand();
      case "convert" -> new ConvertCommand();
      case "ask" -> new AskCommand();
      case "resolve" -> new ResolveCommand();
      case "plan" -> new PlanCommand();
      case "validate" -> new ValidateCommand();
      case "repo" -> new RepoCommand();
      case "serve" -> new ServeCommand();
      case "help" -> new HelpCommand();
      default -> throw new IllegalArgumentException(name);
    };
  }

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
    StartupPreload.startFor(args);
    CommandLine cli = commandLine(System.getenv(), args.length > 0 ? args[0] : null);
    cli.setOut(new PrintWriter(new OutputStreamWriter(new FileOutputStream(FileDescriptor.out), StandardCharsets.UTF_8), true));
    cli.setErr(new PrintWriter(new OutputStreamWriter(new FileOutputStream(FileDescriptor.err), StandardCharsets.UTF_8), true));
    System.exit(execute(cli, args, "1".equals(System.getenv("PDDLS_DEBUG"))));
  }

  /**
   * Runs the command line; a JVM error outside any command (while parsing the options, or in the error
   * handler itself) is one line and exit 1 too.
   */
  static int execute(CommandLine cli, String[] args, boolean debug) {
    try {
      return cli.execute(args);
    } catch (StackOverflowError | OutOfMemoryError e) {
      PrintWriter err = cli.getErr();
      err.println("internal error: " + JvmFailure.of(e).getMessage());
      if (debug || java.util.Arrays.asList(args).contains("--debug")) {
        e.printStackTrace(err);
      }
      err.flush();
      return ExitCodes.INTERNAL_ERROR;
    }
  }

  /** The fully configured command line, for {@code main} and for tests that run it in-process. */
  public static CommandLine commandLine(Map<String, String> environment) {
    return commandLine(environment, null);
  }

  /**
   * The command line for arguments starting with {@code first}: with only that subcommand when it names one
   * other than {@code help} (what it parses, prints and returns is the same), else with all of them (usage
   * help, {@code --version}, a misspelt command's suggestions).
   */
  static CommandLine commandLine(Map<String, String> environment, String first) {
    CommandLine cli = new CommandLine(new PddlsCommand());
    if (first != null && !first.equals("help") && SUBCOMMANDS.contains(first)) {
      cli.addSubcommand(subcommand(first));
    } else {
      for (String name : SUBCOMMANDS) {
        cli.addSubcommand(subcommand(name));
      }
    }
    // picocli would read an argument @FILE as more arguments, with no check: @/dev/zero or @FIFO never ended.
    // Commands read their files themselves, through the input checks (repo query's @FILE too).
    cli.setExpandAtFiles(false);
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
