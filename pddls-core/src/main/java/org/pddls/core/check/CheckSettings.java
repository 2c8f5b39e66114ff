package org.pddls.core.check;

/**
 * Typed settings of the semantic checker.
 *
 * @param strict reject the well-known quirks of published benchmarks ({@code =} without {@code :equality},
 *     {@code :functions} without {@code :fluents}, a type named {@code number}, an object declared twice,
 *     and more generally a feature used without its requirement, which planners ignore and IPC domains
 *     do) instead of warning about them
 * @param maxErrors errors reported before the checker gives up with a fatal "too many errors"
 */
public record CheckSettings(boolean strict, int maxErrors) {
  public static final CheckSettings LENIENT = new CheckSettings(false, 100);
  public static final CheckSettings STRICT = new CheckSettings(true, 100);
}
