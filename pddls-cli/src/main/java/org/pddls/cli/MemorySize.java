package org.pddls.cli;

import java.util.Locale;
import org.pddls.planner.PlannerSettings;

/** Reads a memory option: a share of the JVM's heap ({@code 75%}) or a size ({@code 512m}, {@code 2g}, bytes). */
final class MemorySize {

  private MemorySize() {}

  /** The bytes meant, or -1 when the text is none of these or not positive. */
  static long bytes(String text) {
    String t = text.strip().toLowerCase(Locale.ROOT);
    try {
      if (t.endsWith("%")) {
        double percent = Double.parseDouble(t.substring(0, t.length() - 1));
        return percent > 0 && percent <= 100 ? PlannerSettings.heapShare(percent / 100) : -1;
      }
      long unit = switch (t.isEmpty() ? ' ' : t.charAt(t.length() - 1)) {
        case 'k' -> 1L << 10;
        case 'm' -> 1L << 20;
        case 'g' -> 1L << 30;
        default -> 1;
      };
      String number = unit == 1 ? t : t.substring(0, t.length() - 1);
      double value = Double.parseDouble(number) * unit;
      return value >= 1 && value < Long.MAX_VALUE ? (long) value : -1;
    } catch (NumberFormatException e) {
      return -1;
    }
  }
}
