package org.pddls.planner.external.internal;

import java.io.File;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

/** Checks the adapters' builders share, so that a bad setting fails when it is set, not when it is used. */
public final class SettingChecks {

  private SettingChecks() {}

  /** A copy of a user-given argument list that rejects nulls, naming the setting. */
  public static List<String> arguments(List<String> arguments, String setting) {
    for (String argument : arguments) {
      if (argument == null) {
        throw new IllegalArgumentException(setting + " must not contain null");
      }
    }
    return List.copyOf(arguments);
  }

  public static Duration positive(Duration timeout) {
    if (timeout == null || timeout.isNegative() || timeout.isZero()) {
      throw new IllegalArgumentException("the timeout must be positive, got " + timeout);
    }
    return timeout;
  }

  /**
   * A program named by a relative path ({@code ./plan.sh}) made absolute against the current directory:
   * the planner runs in its temporary directory, where the relative path would name nothing. A bare name
   * ({@code python3}) is left for the PATH lookup.
   */
  public static String program(String program) {
    return program.indexOf('/') >= 0 || program.indexOf(File.separatorChar) >= 0
        ? Path.of(program).toAbsolutePath().toString()
        : program;
  }
}
