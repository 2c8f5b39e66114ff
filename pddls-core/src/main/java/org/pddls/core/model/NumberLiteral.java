package org.pddls.core.model;

import java.math.BigDecimal;
import java.util.Optional;
import java.util.regex.Pattern;

/** A number as written; {@link BigDecimal} keeps its scale, so {@code 1.0} is written back as {@code 1.0}. */
public record NumberLiteral(BigDecimal value, SourceSpan span) implements NumericExpression {
  /** The lexer's NUMBER, with the sign xsd:decimal also allows: digits and one point, never an exponent. */
  private static final Pattern DECIMAL = Pattern.compile("[-+]?([0-9]+(\\.[0-9]*)?|\\.[0-9]+)");

  /**
   * The number a decimal text written elsewhere (PDDL-JSON, RDF) stands for, when PDDL text could write it:
   * a plain decimal; an exponent ({@code 1e999999999}, whose plain form has a billion digits) is not one.
   */
  public static Optional<BigDecimal> parseDecimal(String text) {
    if (text == null || !DECIMAL.matcher(text).matches()) {
      return Optional.empty();
    }
    return Optional.of(new BigDecimal(text.startsWith("+") ? text.substring(1) : text));
  }

  public static NumberLiteral of(String text) {
    return new NumberLiteral(new BigDecimal(text), SourceSpan.NONE);
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
