package org.pddls.cli;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * A size as users write it: {@code 1048576}, {@code 512k}, {@code 64m}, {@code 1g} (also {@code 64M},
 * {@code 64MB}, {@code 64MiB}); the units are powers of 1024.
 */
final class ByteSize implements ITypeConverter<Long> {

  private static final Pattern SIZE = Pattern.compile("(\\d{1,19})\\s*([kmgt]?)(i?b)?");

  @Override
  public Long convert(String value) {
    return parse(value);
  }

  static long parse(String value) {
    Matcher m = SIZE.matcher(value.trim().toLowerCase(Locale.ROOT));
    if (!m.matches()) {
      throw new TypeConversionException(
          "'" + Messages.abbreviate(value) + "' is not a size (e.g. 1048576, 512k, 64m, 1g)");
    }
    int shift = switch (m.group(2)) {
      case "k" -> 10;
      case "m" -> 20;
      case "g" -> 30;
      case "t" -> 40;
      default -> 0;
    };
    long number;
    try {
      number = Long.parseLong(m.group(1));
    } catch (NumberFormatException e) {
      throw new TypeConversionException("'" + Messages.abbreviate(value) + "' is too large a size");
    }
    if (number < 1) {
      throw new TypeConversionException("the size must be positive");
    }
    if (number > (Long.MAX_VALUE >> shift)) {
      return Long.MAX_VALUE;
    }
    return number << shift;
  }

  /** e.g. 256 MB, 1.5 GB, 900 bytes: for messages. */
  static String describe(long bytes) {
    if (bytes < 1024) {
      return bytes + " bytes";
    }
    String[] units = {"KB", "MB", "GB", "TB", "PB", "EB"};
    double v = bytes;
    int u = -1;
    while (v >= 1024 && u < units.length - 1) {
      v /= 1024;
      u++;
    }
    return (v == Math.rint(v) ? String.valueOf((long) v) : String.format(Locale.ROOT, "%.1f", v)) + " " + units[u];
  }
}
