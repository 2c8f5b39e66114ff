package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.Token;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Length;
import org.pddls.core.model.Metric;
import org.pddls.core.model.Optimization;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.antlr.PddlsGrammar;

/** Builds a {@link Domain} or {@link Problem} from a parse tree free of syntax errors. */
final class DocumentBuilder {

  private static final List<String> DOMAIN_ORDER =
      List.of(":requirements", ":types", ":constants", ":predicates", ":functions", ":constraints", "structures");
  private static final List<String> PROBLEM_ORDER =
      List.of(":domain", ":requirements", ":objects", ":init", ":goal", ":constraints", ":metric", ":length");

  private final Builders b;
  private final StructureBuilder structures;

  DocumentBuilder(Builders b) {
    this.b = b;
    this.structures = new StructureBuilder(b);
  }

  PddlDocument document(PddlsGrammar.DocumentContext ctx) {
    return ctx.domain() != null ? domain(ctx.domain()) : problem(ctx.problem());
  }

  private Domain domain(PddlsGrammar.DomainContext ctx) {
    Domain.Builder domain = Domain.builder(b.name(ctx.name().getStart())).span(b.span(ctx));
    SectionTracker sections = domainSections();
    for (PddlsGrammar.DomainSectionContext section : ctx.domainSection()) {
      domainSection(domain, sections, (ParserRuleContext) section.getChild(0));
    }
    return domain.build();
  }

  SectionTracker domainSections() {
    return new SectionTracker(b, "domain", DOMAIN_ORDER);
  }

  SectionTracker problemSections() {
    return new SectionTracker(b, "problem", PROBLEM_ORDER);
  }

  /** One section of a domain; the streaming parse calls this once per section, the tree walk above too. */
  void domainSection(Domain.Builder domain, SectionTracker sections, ParserRuleContext def) {
    if (def instanceof PddlsGrammar.ActionDefContext a) {
      sections.enter("structures", b.span(def), true);
      domain.structure(structures.action(a));
      return;
    }
    if (def instanceof PddlsGrammar.DurativeActionDefContext a) {
      sections.enter("structures", b.span(def), true);
      domain.structure(structures.durativeAction(a));
      return;
    }
    if (def instanceof PddlsGrammar.DerivedDefContext d) {
      sections.enter("structures", b.span(def), true);
      domain.structure(structures.derived(d));
      return;
    }
    if (!sections.enter(keyword(def).getText(), b.span(def), false)) {
      return;
    }
    if (def instanceof PddlsGrammar.RequirementsDefContext r) {
      domain.requirements(requirements(r));
    } else if (def instanceof PddlsGrammar.TypesDefContext t) {
      domain.types(b.typedLists.names(t.typedNames()));
    } else if (def instanceof PddlsGrammar.ConstantsDefContext c) {
      domain.constants(b.typedLists.names(c.typedNames()));
    } else if (def instanceof PddlsGrammar.PredicatesDefContext p) {
      domain.predicates(predicates(p));
    } else if (def instanceof PddlsGrammar.FunctionsDefContext f) {
      domain.functions(b.typedLists.functions(f));
    } else if (def instanceof PddlsGrammar.ConstraintsDefContext c) {
      domain.constraints(b.formulas.goalOrEmpty(c.goalOrEmpty()));
    } else if (def instanceof PddlsGrammar.ContextDefContext c) {
      domain.context(b.contexts.context(c));
    }
  }

  private Problem problem(PddlsGrammar.ProblemContext ctx) {
    Problem.Builder problem = Problem.builder(b.name(ctx.name().getStart()), "").span(b.span(ctx));
    SectionTracker sections = problemSections();
    for (PddlsGrammar.ProblemSectionContext section : ctx.problemSection()) {
      problemSection(problem, sections, (ParserRuleContext) section.getChild(0));
    }
    requireDomain(sections, ctx.name().getStart(), b.span(ctx));
    return problem.build();
  }

  /** One section of a problem; the streaming parse calls this once per section, the tree walk above too. */
  void problemSection(Problem.Builder problem, SectionTracker sections, ParserRuleContext def) {
    if (!sections.enter(keyword(def).getText(), b.span(def), false)) {
      return;
    }
    if (def instanceof PddlsGrammar.DomainRefContext d) {
      problem.domain(b.name(d.name().getStart()));
    } else if (def instanceof PddlsGrammar.RequirementsDefContext r) {
      problem.requirements(requirements(r));
    } else if (def instanceof PddlsGrammar.ObjectsDefContext o) {
      problem.objects(b.typedLists.names(o.typedNames()));
    } else if (def instanceof PddlsGrammar.InitDefContext i) {
      problem.init(b.init.all(i));
    } else if (def instanceof PddlsGrammar.GoalDefContext g) {
      problem.goal(b.formulas.goalOrEmpty(g.goalOrEmpty()));
    } else if (def instanceof PddlsGrammar.ConstraintsDefContext c) {
      problem.constraints(b.formulas.goalOrEmpty(c.goalOrEmpty()));
    } else if (def instanceof PddlsGrammar.MetricDefContext m) {
      problem.metric(metric(m));
    } else if (def instanceof PddlsGrammar.LengthDefContext l) {
      problem.length(length(l));
    } else if (def instanceof PddlsGrammar.ContextDefContext c) {
      problem.context(b.contexts.context(c));
    }
  }

  /** The end of a problem: it must have named its domain. */
  void requireDomain(SectionTracker sections, Token name, org.pddls.core.model.SourceSpan problemSpan) {
    if (!sections.has(":domain")) {
      b.error(
          problemSpan,
          "missing-domain",
          "problem '" + name.getText() + "' names no domain",
          "add (:domain NAME) after (problem " + name.getText() + ")");
    }
  }

  /** The section keyword: the token after the '('. */
  private static Token keyword(ParserRuleContext def) {
    return ((org.antlr.v4.runtime.tree.TerminalNode) def.getChild(1)).getSymbol();
  }

  private static List<String> requirements(PddlsGrammar.RequirementsDefContext ctx) {
    List<String> result = new ArrayList<>(ctx.requirement().size());
    for (PddlsGrammar.RequirementContext r : ctx.requirement()) {
      result.add(r.getStart().getText());
    }
    return result;
  }

  private List<PredicateDeclaration> predicates(PddlsGrammar.PredicatesDefContext ctx) {
    List<PredicateDeclaration> result = new ArrayList<>(ctx.predicateSkeleton().size());
    for (PddlsGrammar.PredicateSkeletonContext p : ctx.predicateSkeleton()) {
      result.add(
          new PredicateDeclaration(
              b.name(p.name().getStart()), b.typedLists.variables(p.typedVariables()), b.span(p)));
    }
    return result;
  }

  private Metric metric(PddlsGrammar.MetricDefContext ctx) {
    Optimization optimization =
        ctx.optimization().MINIMIZE() != null ? Optimization.MINIMIZE : Optimization.MAXIMIZE;
    return new Metric(optimization, b.functionsFirst.numeric(ctx.expression()), b.span(ctx));
  }

  private Length length(PddlsGrammar.LengthDefContext ctx) {
    Integer serial = null;
    Integer parallel = null;
    for (PddlsGrammar.LengthBoundContext bound : ctx.lengthBound()) {
      Integer value = integer(bound.NUMBER().getSymbol());
      if (bound.K_SERIAL() != null) {
        serial = value;
      } else {
        parallel = value;
      }
    }
    return new Length(serial, parallel, b.span(ctx));
  }

  private Integer integer(Token token) {
    try {
      int value = Integer.parseInt(token.getText());
      if (value >= 0) {
        return value;
      }
    } catch (NumberFormatException ignored) {
      // reported below
    }
    b.error(
        b.span(token),
        "syntax",
        "a plan length must be a whole number, found '" + token.getText() + "'",
        "write a non-negative integer such as 10");
    return 0;
  }
}
