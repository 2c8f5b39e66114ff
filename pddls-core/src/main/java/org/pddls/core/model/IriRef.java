package org.pddls.core.model;

import java.util.regex.Pattern;

/**
 * An IRI as written in a {@code :context}: bare ({@code uri:cril/action/clear}, {@code k:Item}), in angle
 * brackets ({@code <http://...>}) or quoted ({@code "contexts/kitchen.jsonld"}). The text is kept exactly;
 * whether a bare {@code a:b} is an absolute IRI or a compact one is for the JSON-LD processor to decide.
 *
 * <p>The form is presentation, like the span: two refs with the same text are equal whatever their form,
 * and the canonical writer writes {@link #canonicalForm(String, boolean)}. That is what lets a context
 * survive a trip through JSON-LD, where a string does not remember how it was written.
 */
public record IriRef(String text, Form form, SourceSpan span) {

  public enum Form {
    BARE,
    ANGLE,
    QUOTED
  }

  // The lexer's IRI and NAME tokens: what may stand bare in PDDLS text.
  private static final Pattern BARE_IRI =
      Pattern.compile("[A-Za-z][A-Za-z0-9_.+\\-]*:[^\\s();\"<>]*");
  private static final Pattern HAS_SCHEME = Pattern.compile("[A-Za-z][A-Za-z0-9+.\\-]*:.*");

  public static IriRef bare(String text) {
    return new IriRef(text, Form.BARE, SourceSpan.NONE);
  }

  /**
   * How PDDLS writes an IRI when only its text matters: bare when it is one PDDL token, else in angle
   * brackets, else quoted. A context reference is written in angle brackets when absolute and quoted
   * otherwise (a file name), so that a reader sees which is which.
   */
  public static Form canonicalForm(String text, boolean reference) {
    boolean angleSafe = !text.isEmpty() && text.chars().noneMatch(c -> c <= ' ' || c == '"' || c == '<' || c == '>');
    if (reference) {
      return HAS_SCHEME.matcher(text).matches() && angleSafe ? Form.ANGLE : Form.QUOTED;
    }
    if (BARE_IRI.matcher(text).matches() || PddlNames.isValid(text)) {
      return Form.BARE;
    }
    return angleSafe ? Form.ANGLE : Form.QUOTED;
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof IriRef other && text.equals(other.text);
  }

  @Override
  public int hashCode() {
    return text.hashCode();
  }
}
