package org.pddls.core.write.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import org.pddls.core.model.Action;
import org.pddls.core.model.Context;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.Formula;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.Length;
import org.pddls.core.model.Metric;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TypedName;

/**
 * Writes whole documents: the {@code define} frame and its sections in the order of the BNF (with
 * {@code :context} right after {@code :requirements}, as in the PDDLS grammar). Long sections such as
 * {@code :init} are streamed element by element, so no layout tree of a whole problem is ever built.
 */
public final class DocumentWriter {

  private static final String SEMANTICS = ":semantics";

  private final boolean includeContext;
  private final LayoutPrinter out;

  private DocumentWriter(boolean includeContext, int indent, Appendable out) {
    this.includeContext = includeContext;
    this.out = new LayoutPrinter(out, indent);
  }

  /** Writes {@code document} to {@code out}; I/O failures surface as {@link java.io.UncheckedIOException}. */
  public static void write(PddlDocument document, boolean includeContext, int indent, Appendable out) {
    DocumentWriter writer = new DocumentWriter(includeContext, indent, out);
    if (document instanceof Domain d) {
      writer.domain(d);
    } else {
      writer.problem((Problem) document);
    }
  }

  private void domain(Domain d) {
    out.raw("(define (domain ").raw(d.name()).raw(")");
    header(d.requirements(), d.context());
    typedSection(":types", d.types());
    typedSection(":constants", d.constants());
    if (!d.predicates().isEmpty()) {
      streamedSection(":predicates", d.predicates(), ModelLayout::predicate);
    }
    if (!d.functions().isEmpty()) {
      functions(d.functions());
    }
    formulaSection(":constraints", d.constraints());
    for (Structure s : d.structures()) {
      out.raw("\n");
      section(structure(s));
    }
    out.newline(0).raw(")\n");
  }

  private void problem(Problem p) {
    out.raw("(define (problem ").raw(p.name()).raw(")");
    section(Sx.node(Sx.NEVER_BREAK, Sx.text(":domain"), Sx.text(p.domain())));
    header(p.requirements(), p.context());
    typedSection(":objects", p.objects());
    // :init is mandatory in PDDL, so it is written even when empty.
    streamedSection(":init", p.init(), ModelLayout.AS_WRITTEN::init);
    formulaSection(":goal", p.goal());
    formulaSection(":constraints", p.constraints());
    metric(p.metric());
    length(p.length());
    out.newline(0).raw(")\n");
  }

  private void header(List<String> requirements, Context context) {
    List<Sx> items = new ArrayList<>();
    items.add(Sx.text(":requirements"));
    for (String r : requirements) {
      if (includeContext || !r.toLowerCase(Locale.ROOT).equals(SEMANTICS)) {
        items.add(Sx.text(r));
      }
    }
    if (items.size() > 1) {
      section(Sx.node(1, items));
    }
    if (includeContext && context != null) {
      List<Sx> entries = new ArrayList<>();
      entries.add(Sx.text(":context"));
      context.entries().forEach(e -> entries.add(ModelLayout.contextEntry(e)));
      section(Sx.broken(1, entries));
    }
  }

  private void typedSection(String keyword, List<TypedName> names) {
    if (names.isEmpty()) {
      return;
    }
    List<Sx> items = new ArrayList<>();
    items.add(Sx.text(keyword));
    items.addAll(ModelLayout.typedGroups(names));
    section(Sx.node(1, items));
  }

  private void formulaSection(String keyword, Formula formula) {
    if (formula != null) {
      section(Sx.node(2, Sx.text(keyword), ModelLayout.AS_WRITTEN.formula(formula)));
    }
  }

  /** A section with one element per line, laid out one element at a time. */
  private <T> void streamedSection(String keyword, List<T> elements, Function<T, Sx> layout) {
    out.newline(1).raw("(").raw(keyword);
    for (T element : elements) {
      out.newline(2);
      out.print(layout.apply(element), 2);
    }
    out.raw(")");
  }

  private void functions(List<FunctionDeclaration> functions) {
    int lastTyped = -1;
    for (int i = 0; i < functions.size(); i++) {
      if (functions.get(i).type() != null) {
        lastTyped = i;
      }
    }
    out.newline(1).raw("(:functions");
    for (int i = 0; i < functions.size(); i++) {
      out.newline(2);
      out.print(ModelLayout.function(functions.get(i), i < lastTyped), 2);
    }
    out.raw(")");
  }

  private void metric(Metric metric) {
    if (metric != null) {
      section(
          Sx.node(
              2,
              Sx.text(":metric"),
              Sx.text(metric.optimization().keyword()),
              ModelLayout.AS_WRITTEN.expression(metric.expression())));
    }
  }

  private void length(Length length) {
    if (length == null) {
      return;
    }
    List<Sx> items = new ArrayList<>();
    items.add(Sx.text(":length"));
    if (length.serial() != null) {
      items.add(Sx.node(Sx.NEVER_BREAK, Sx.text(":serial"), Sx.text(length.serial().toString())));
    }
    if (length.parallel() != null) {
      items.add(Sx.node(Sx.NEVER_BREAK, Sx.text(":parallel"), Sx.text(length.parallel().toString())));
    }
    section(Sx.node(Sx.NEVER_BREAK, items));
  }

  private void section(Sx sx) {
    out.newline(1);
    out.print(sx, 1);
  }

  private static Sx structure(Structure s) {
    if (s instanceof DerivedPredicate d) {
      return Sx.node(
          2,
          Sx.text(":derived"),
          ModelLayout.declaration(d.predicate(), d.parameters()),
          ModelLayout.AS_WRITTEN.formula(d.body()));
    }
    List<Sx> items = new ArrayList<>();
    if (s instanceof Action a) {
      items.add(Sx.text(":action"));
      items.add(Sx.text(a.name()));
      items.add(new Sx.Pair(":parameters", ModelLayout.typedList(a.parameters())));
      optional(items, ":precondition", a.precondition(), ModelLayout.AS_WRITTEN::formula);
      optional(items, ":effect", a.effect(), ModelLayout.AS_WRITTEN::effect);
    } else {
      DurativeAction a = (DurativeAction) s;
      items.add(Sx.text(":durative-action"));
      items.add(Sx.text(a.name()));
      items.add(new Sx.Pair(":parameters", ModelLayout.typedList(a.parameters())));
      optional(items, ":duration", a.duration(), ModelLayout.AS_WRITTEN::formula);
      optional(items, ":condition", a.condition(), ModelLayout.AS_WRITTEN::formula);
      optional(items, ":effect", a.effect(), ModelLayout.AS_WRITTEN::effect);
    }
    return Sx.broken(2, items);
  }

  private static <T> void optional(List<Sx> items, String key, T value, Function<T, Sx> layout) {
    if (value != null) {
      items.add(new Sx.Pair(key, layout.apply(value)));
    }
  }
}
