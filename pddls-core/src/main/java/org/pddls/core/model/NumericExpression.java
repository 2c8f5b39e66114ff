package org.pddls.core.model;

/** A numeric expression (f-exp of the PDDL 3.1 BNF). */
public sealed interface NumericExpression extends Expression
    permits NumberLiteral, FunctionTerm, Arithmetic, SpecialValue, IsViolated {}
