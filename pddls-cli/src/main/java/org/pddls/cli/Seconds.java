package org.pddls.cli;

import java.time.Duration;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * A time limit in seconds as users write it ({@code 30}, {@code 0.5}, {@code 1e14}): positive; anything
 * longer than {@link #MAX} (over 31 years, which no run reaches) is taken as {@link #MAX}.
 */
final class Seconds implements ITypeConverter<Duration> {

  static final Duration MAX = Duration.ofSeconds(1_000_000_000L);

  @Override
  public Duration convert(String value) {
    double seconds;
    try {
      seconds = Double.parseDouble(value.trim());
    } catch (NumberFormatException e) {
      throw new TypeConversionException("'" + Messages.abbreviate(value) + "' is not a number of seconds");
    }
    if (!(seconds > 0)) {
      throw new TypeConversionException("the timeout must be a positive number of seconds, not " + Messages.abbreviate(value));
    }
    if (seconds >= MAX.getSeconds()) {
      return MAX;
    }
    return Duration.ofNanos(Math.max(1_000_000L, Math.round(seconds * 1e9)));
  }

  /** e.g. {@code 60 s}, {@code 0.5 s}: for hints. */
  static String describe(Duration d) {
    double s = d.toNanos() / 1e9;
    return (s == Math.rint(s) ? String.valueOf((long) s) : String.valueOf(s)) + " s";
  }
}
