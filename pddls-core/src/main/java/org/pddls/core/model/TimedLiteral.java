package org.pddls.core.model;

import java.math.BigDecimal;

/** {@code (at time literal)}: a timed initial literal. */
public record TimedLiteral(BigDecimal time, InitElement literal, SourceSpan span) implements InitElement {}
