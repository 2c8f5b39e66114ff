package org.pddls.jena.json;

/**
 * Typed settings of the PDDL-JSON reader and writer.
 *
 * @param pretty indent the written JSON (one member per line)
 * @param maxNestingDepth deepest JSON nesting read; deeper input is an error, not a stack overflow
 * @param maxErrors errors reported before giving up on an input
 */
public record PddlJsonSettings(boolean pretty, int maxNestingDepth, int maxErrors) {
  public static final PddlJsonSettings DEFAULT = new PddlJsonSettings(true, 1000, 100);

  public PddlJsonSettings withPretty(boolean value) {
    return new PddlJsonSettings(value, maxNestingDepth, maxErrors);
  }
}
