package org.pddls.core.model;

/**
 * An IRI as written in a {@code :context}: bare ({@code uri:cril/action/clear}, {@code k:Item}), in angle
 * brackets ({@code <http://...>}) or quoted ({@code "contexts/kitchen.jsonld"}). The text is kept exactly;
 * whether a bare {@code a:b} is an absolute IRI or a compact one is for the JSON-LD processor to decide.
 */
public record IriRef(String text, Form form, SourceSpan span) {

  public enum Form {
    BARE,
    ANGLE,
    QUOTED
  }

  public static IriRef bare(String text) {
    return new IriRef(text, Form.BARE, SourceSpan.NONE);
  }
}
