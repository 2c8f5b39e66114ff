package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.ParseTree;
import org.antlr.v4.runtime.tree.TerminalNode;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypedName;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * Groups the flat sequences of the grammar ({@code a b - t c}) into typed names: a type applies to every
 * name since the previous type; names after the last type have none ({@code null}, not "object").
 */
final class TypedListBuilder {

  private final Builders b;

  TypedListBuilder(Builders b) {
    this.b = b;
  }

  List<TypedName> names(PddlsGrammar.TypedNamesContext ctx) {
    return group(ctx);
  }

  List<TypedName> variables(PddlsGrammar.TypedVariablesContext ctx) {
    return group(ctx);
  }

  Type type(PddlsGrammar.TypeContext ctx) {
    if (ctx.EITHER() == null) {
      return new Type.Primitive(b.name(ctx.name(0).getStart()));
    }
    List<String> names = new ArrayList<>(ctx.name().size());
    for (PddlsGrammar.NameContext n : ctx.name()) {
      names.add(b.name(n.getStart()));
    }
    return new Type.Either(names);
  }

  /** Children are names (rule nodes) or variables (tokens), and '-' tokens each followed by a type. */
  private List<TypedName> group(ParserRuleContext ctx) {
    int count = ctx.getChildCount();
    List<TypedName> result = new ArrayList<>(count);
    int pendingFrom = 0;
    for (int i = 0; i < count; i++) {
      ParseTree child = ctx.getChild(i);
      if (child instanceof PddlsGrammar.NameContext name) {
        result.add(new TypedName(b.name(name.getStart()), null, b.span(name)));
      } else if (child instanceof TerminalNode t && t.getSymbol().getType() == PddlsLexer.VARIABLE) {
        result.add(new TypedName(t.getText(), null, b.span(t.getSymbol())));
      } else if (child instanceof TerminalNode t && t.getSymbol().getType() == PddlsLexer.MINUS) {
        PddlsGrammar.TypeContext typeCtx = (PddlsGrammar.TypeContext) ctx.getChild(++i);
        pendingFrom = typePending(result, pendingFrom, type(typeCtx), t.getSymbol(), typeCtx.getText());
      }
    }
    return result;
  }

  /**
   * Gives the names since the last {@code - type} their type; returns where the next group starts. A
   * {@code - type} with no names before it is a quirk: published benchmarks have it (woodworking's
   * {@code - board}) and it is harmless.
   */
  private int typePending(List<TypedName> result, int pendingFrom, Type type, Token dash, String typeText) {
    if (pendingFrom == result.size()) {
      b.quirk(
          b.span(dash),
          "typed-list",
          "'- " + typeText + "' has no names before it",
          "write the names of this type before the '-'");
    }
    for (int k = pendingFrom; k < result.size(); k++) {
      TypedName n = result.get(k);
      result.set(k, new TypedName(n.name(), type, n.span()));
    }
    return result.size();
  }

  /**
   * Whether {@code tokens[from, to)} is a typed list of names and {@code - name} only (no {@code either}):
   * what big {@code :objects} sections are, and what {@link #plainNames} builds without a parse tree.
   */
  static boolean isPlain(List<Token> tokens, int from, int to) {
    for (int i = from; i < to; i++) {
      int type = tokens.get(i).getType();
      if (type == PddlsLexer.MINUS) {
        if (++i >= to || !TokenSets.isName(tokens.get(i).getType())) {
          return false;
        }
      } else if (!TokenSets.isName(type)) {
        return false;
      }
    }
    return true;
  }

  /** The grouping of {@link #group} over a plain list (see {@link #isPlain}), straight from the tokens. */
  List<TypedName> plainNames(List<Token> tokens, int from, int to) {
    List<TypedName> result = new ArrayList<>(to - from);
    int pendingFrom = 0;
    for (int i = from; i < to; i++) {
      Token t = tokens.get(i);
      if (t.getType() != PddlsLexer.MINUS) {
        result.add(new TypedName(b.name(t), null, b.span(t)));
        continue;
      }
      Token typeName = tokens.get(++i);
      pendingFrom = typePending(result, pendingFrom, new Type.Primitive(b.name(typeName)), t, typeName.getText());
    }
    return result;
  }

  /** {@code (f ?x - t) (g) - number (h) - location}: the same grouping over function skeletons. */
  List<FunctionDeclaration> functions(PddlsGrammar.FunctionsDefContext ctx) {
    List<FunctionDeclaration> result = new ArrayList<>();
    int pendingFrom = 0;
    for (PddlsGrammar.FunctionEntryContext entry : ctx.functionEntry()) {
      PddlsGrammar.FunctionSkeletonContext skeleton = entry.functionSkeleton();
      if (skeleton != null) {
        result.add(
            new FunctionDeclaration(
                b.name(skeleton.name().getStart()),
                variables(skeleton.typedVariables()),
                null,
                b.span(skeleton)));
        continue;
      }
      Type type = type(entry.type());
      Token minus = entry.MINUS().getSymbol();
      if (pendingFrom == result.size()) {
        b.quirk(
            b.span(minus),
            "typed-list",
            "'- " + entry.type().getText() + "' has no function before it",
            "write the functions of this type before the '-'");
      }
      for (int k = pendingFrom; k < result.size(); k++) {
        FunctionDeclaration f = result.get(k);
        SourceSpan span = f.span();
        result.set(k, new FunctionDeclaration(f.name(), f.parameters(), type, span));
      }
      pendingFrom = result.size();
    }
    return result;
  }
}
