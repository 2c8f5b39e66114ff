package org.pddls.bench;

/** What the benchmarks' option parsers share: reading the value that follows an option. */
public final class OptionValues {

  private OptionValues() {}

  /** {@code args[i]}, the value of {@code option}; an error naming the option when the arguments ended. */
  public static String value(String[] args, int i, String option) {
    if (i >= args.length) {
      throw new IllegalArgumentException(option + " needs a value");
    }
    return args[i];
  }
}
