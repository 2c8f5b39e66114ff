package org.pddls.cli;

/** Text from the input quoted in messages, kept readable however long the input is. */
final class Messages {

  /** The most characters of a quoted name or value before it is cut. */
  static final int MAX_QUOTED = 80;

  private Messages() {}

  /** {@code text} itself, or its first 80 characters and {@code …(N chars)}. */
  static String abbreviate(String text) {
    if (text == null || text.length() <= MAX_QUOTED) {
      return text;
    }
    return text.substring(0, MAX_QUOTED) + "…(" + text.length() + " chars)";
  }
}
