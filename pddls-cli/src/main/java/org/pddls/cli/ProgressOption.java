package org.pddls.cli;

import java.io.PrintWriter;
import picocli.CommandLine.Option;

/** {@code --progress auto|always|never}: whether long commands show their stages on stderr. */
final class ProgressOption {

  enum When { AUTO, ALWAYS, NEVER }

  @Option(names = "--progress", paramLabel = "WHEN", defaultValue = "auto",
      description = "Show stages on stderr: auto (on a terminal only; default), always (e.g. in CI logs), never.",
      converter = WhenConverter.class)
  When when = When.AUTO;

  /** {@code --quiet} wins over everything. */
  Progress progress(String command, boolean quiet, PrintWriter err) {
    boolean shown = !quiet && switch (when) {
      case ALWAYS -> true;
      case NEVER -> false;
      case AUTO -> System.console() != null;
    };
    return new Progress(command, err, shown);
  }

  static final class WhenConverter implements picocli.CommandLine.ITypeConverter<When> {
    @Override
    public When convert(String value) {
      try {
        return When.valueOf(value.trim().toUpperCase(java.util.Locale.ROOT));
      } catch (IllegalArgumentException e) {
        throw new picocli.CommandLine.TypeConversionException(
            "'" + value + "' is not one of auto, always, never");
      }
    }
  }
}
