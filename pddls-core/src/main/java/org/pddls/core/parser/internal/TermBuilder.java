package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.Term;
import org.pddls.core.model.Variable;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsGrammarBaseVisitor;

/** Terms of atoms and function applications: names, variables and (object) function terms. */
final class TermBuilder extends PddlsGrammarBaseVisitor<Term> {

  private final Builders b;

  TermBuilder(Builders b) {
    this.b = b;
  }

  List<Term> all(List<PddlsGrammar.TermContext> ctxs) {
    if (ctxs.isEmpty()) {
      return List.of();
    }
    List<Term> result = new ArrayList<>(ctxs.size());
    for (PddlsGrammar.TermContext t : ctxs) {
      result.add(t.accept(this));
    }
    return result;
  }

  @Override
  public Term visitNameTerm(PddlsGrammar.NameTermContext ctx) {
    return new ObjectName(b.name(ctx.getStart()), b.span(ctx.getStart()));
  }

  @Override
  public Term visitVariableTerm(PddlsGrammar.VariableTermContext ctx) {
    return new Variable(b.name(ctx.getStart()), b.span(ctx.getStart()));
  }

  @Override
  public Term visitFunctionTerm(PddlsGrammar.FunctionTermContext ctx) {
    return new FunctionTerm(b.name(ctx.headName().getStart()), all(ctx.term()), b.span(ctx));
  }

  /** The target of an update or an initial assignment: {@code (f t...)} or a bare 0-ary {@code f}. */
  FunctionTerm functionHead(PddlsGrammar.FunctionHeadContext ctx) {
    if (ctx.headName() != null) {
      return new FunctionTerm(b.name(ctx.headName().getStart()), all(ctx.term()), b.span(ctx));
    }
    return new FunctionTerm(b.name(ctx.name().getStart()), List.of(), b.span(ctx));
  }
}
