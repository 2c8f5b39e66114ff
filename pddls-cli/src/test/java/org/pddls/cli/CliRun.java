package org.pddls.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.Map;
import picocli.CommandLine;

/** Runs {@code pddls} in-process, as {@code main} would, with stdout and stderr captured. */
record CliRun(int exitCode, String out, String err) {

  static CliRun run(String... args) {
    return run(Map.of(), null, null, args);
  }

  /** With an extra subcommand, e.g. one that fails on purpose. */
  static CliRun runWith(String name, Object subcommand, String... args) {
    return run(Map.of(), name, subcommand, args);
  }

  static CliRun run(Map<String, String> environment, String name, Object subcommand, String... args) {
    CommandLine cli = PddlsCommand.commandLine(environment);
    if (subcommand != null) {
      cli.addSubcommand(name, subcommand);
    }
    StringWriter out = new StringWriter();
    StringWriter err = new StringWriter();
    cli.setOut(new PrintWriter(out, true));
    cli.setErr(new PrintWriter(err, true));
    int code = cli.execute(args);
    return new CliRun(code, out.toString(), err.toString());
  }

  @Override
  public String toString() {
    return "exit " + exitCode + "\n--- stdout\n" + out + "--- stderr\n" + err;
  }
}
