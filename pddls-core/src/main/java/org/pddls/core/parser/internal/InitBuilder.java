package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.Token;
import org.pddls.core.model.Atom;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Not;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Term;
import org.pddls.core.model.TimedLiteral;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsGrammarBaseVisitor;
import org.pddls.core.parser.antlr.PddlsLexer;

/** The elements of {@code :init}; the hot path of big problems, so no detours. */
final class InitBuilder extends PddlsGrammarBaseVisitor<InitElement> {

  private final Builders b;

  InitBuilder(Builders b) {
    this.b = b;
  }

  List<InitElement> all(PddlsGrammar.InitDefContext ctx) {
    List<PddlsGrammar.InitElementContext> elements = ctx.initElement();
    List<InitElement> result = new ArrayList<>(elements.size());
    for (PddlsGrammar.InitElementContext e : elements) {
      result.add(e.accept(this));
    }
    return result;
  }

  @Override
  public InitElement visitInitPositive(PddlsGrammar.InitPositiveContext ctx) {
    return atom(ctx.initAtom());
  }

  @Override
  public InitElement visitInitNegated(PddlsGrammar.InitNegatedContext ctx) {
    return new Not(atom(ctx.initAtom()), b.span(ctx));
  }

  @Override
  public InitElement visitInitAssignment(PddlsGrammar.InitAssignmentContext ctx) {
    return new FluentAssignment(
        b.terms.functionHead(ctx.functionHead()), b.objectsFirst.build(ctx.expression()), b.span(ctx));
  }

  @Override
  public InitElement visitInitTimed(PddlsGrammar.InitTimedContext ctx) {
    return new TimedLiteral(b.number(ctx.NUMBER().getSymbol()), ctx.initElement().accept(this), b.span(ctx));
  }

  /**
   * The overwhelmingly common init element, a plain atom {@code ( headName name* )} with nothing nested:
   * exactly the grammar's {@code initPositive}/{@code initAtom} alternative (no other alternative of
   * {@code initElement} starts with a headName token and has names only), built straight from the tokens
   * of one element. Null for anything else, which then goes through the grammar.
   */
  Atom plainAtom(List<Token> tokens) {
    int n = tokens.size();
    if (n < 3
        || tokens.get(0).getType() != PddlsLexer.LP
        || tokens.get(n - 1).getType() != PddlsLexer.RP
        || !TokenSets.isHeadName(tokens.get(1).getType())) {
      return null;
    }
    for (int i = 2; i < n - 1; i++) {
      if (!TokenSets.isName(tokens.get(i).getType())) {
        return null;
      }
    }
    List<Term> args;
    if (n == 3) {
      args = List.of();
    } else {
      args = new ArrayList<>(n - 3);
      for (int i = 2; i < n - 1; i++) {
        Token t = tokens.get(i);
        args.add(new ObjectName(b.name(t), b.span(t)));
      }
    }
    return new Atom(b.name(tokens.get(1)), args, b.spans.between(tokens.get(0), tokens.get(n - 1)));
  }

  /**
   * The second most common init element, a numeric fluent's value {@code (= (headName name*) NUMBER)}:
   * exactly the grammar's {@code initAssignment} with the {@code functionHead} alternative
   * {@code LP headName term* RP} (names only: {@code nameTerm}) and a {@code numberExpression}, built as
   * the visitors below build it. Null for anything else.
   */
  FluentAssignment plainAssignment(List<Token> tokens) {
    int n = tokens.size();
    if (n < 6
        || tokens.get(0).getType() != PddlsLexer.LP
        || tokens.get(1).getType() != PddlsLexer.EQ
        || tokens.get(2).getType() != PddlsLexer.LP
        || !TokenSets.isHeadName(tokens.get(3).getType())
        || tokens.get(n - 3).getType() != PddlsLexer.RP
        || tokens.get(n - 2).getType() != PddlsLexer.NUMBER
        || tokens.get(n - 1).getType() != PddlsLexer.RP) {
      return null;
    }
    for (int i = 4; i < n - 3; i++) {
      if (!TokenSets.isName(tokens.get(i).getType())) {
        return null;
      }
    }
    List<Term> args;
    if (n == 6) {
      args = List.of();
    } else {
      args = new ArrayList<>(n - 7);
      for (int i = 4; i < n - 3; i++) {
        Token t = tokens.get(i);
        args.add(new ObjectName(b.name(t), b.span(t)));
      }
    }
    FunctionTerm head = new FunctionTerm(b.name(tokens.get(3)), args, b.spans.between(tokens.get(2), tokens.get(n - 3)));
    Token number = tokens.get(n - 2);
    return new FluentAssignment(
        head, new NumberLiteral(b.number(number), b.span(number)), b.spans.between(tokens.get(0), tokens.get(n - 1)));
  }

  private Atom atom(PddlsGrammar.InitAtomContext ctx) {
    List<PddlsGrammar.NameContext> names = ctx.name();
    List<Term> args;
    if (names.isEmpty()) {
      args = List.of();
    } else {
      args = new ArrayList<>(names.size());
      for (PddlsGrammar.NameContext n : names) {
        args.add(new ObjectName(b.name(n.getStart()), b.span(n.getStart())));
      }
    }
    return new Atom(b.name(ctx.headName().getStart()), args, b.span(ctx));
  }
}
