package org.pddls.core.model;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A PDDL 3.1 domain, with the PDDLS {@code :context}. Immutable; build one with {@link #builder(String)} or
 * derive one from another with {@link #toBuilder()}. Optional sections are {@code null} when absent.
 */
public record Domain(
    String name,
    List<String> requirements,
    Context context,
    List<TypedName> types,
    List<TypedName> constants,
    List<PredicateDeclaration> predicates,
    List<FunctionDeclaration> functions,
    Formula constraints,
    List<Structure> structures,
    SourceSpan span)
    implements PddlDocument {

  public Domain {
    Objects.requireNonNull(name, "name");
    requirements = List.copyOf(requirements);
    types = List.copyOf(types);
    constants = List.copyOf(constants);
    predicates = List.copyOf(predicates);
    functions = List.copyOf(functions);
    structures = List.copyOf(structures);
    span = Objects.requireNonNullElse(span, SourceSpan.NONE);
  }

  public static Builder builder(String name) {
    return new Builder(name);
  }

  public Builder toBuilder() {
    Builder b = new Builder(name);
    b.requirements.addAll(requirements);
    b.context = context;
    b.types.addAll(types);
    b.constants.addAll(constants);
    b.predicates.addAll(predicates);
    b.functions.addAll(functions);
    b.constraints = constraints;
    b.structures.addAll(structures);
    b.span = span;
    return b;
  }

  public List<Action> actions() {
    return structures.stream().filter(Action.class::isInstance).map(Action.class::cast).toList();
  }

  /** Builds a {@link Domain}; not thread-safe, as builders are. */
  public static final class Builder {
    private String name;
    private final List<String> requirements = new ArrayList<>();
    private Context context;
    private final List<TypedName> types = new ArrayList<>();
    private final List<TypedName> constants = new ArrayList<>();
    private final List<PredicateDeclaration> predicates = new ArrayList<>();
    private final List<FunctionDeclaration> functions = new ArrayList<>();
    private Formula constraints;
    private final List<Structure> structures = new ArrayList<>();
    private SourceSpan span = SourceSpan.NONE;

    private Builder(String name) {
      this.name = name;
    }

    public Builder name(String value) {
      this.name = value;
      return this;
    }

    public Builder requirement(String value) {
      requirements.add(value);
      return this;
    }

    public Builder requirements(List<String> values) {
      requirements.clear();
      requirements.addAll(values);
      return this;
    }

    public Builder context(Context value) {
      this.context = value;
      return this;
    }

    public Builder type(TypedName value) {
      types.add(value);
      return this;
    }

    public Builder types(List<TypedName> values) {
      types.clear();
      types.addAll(values);
      return this;
    }

    public Builder constant(TypedName value) {
      constants.add(value);
      return this;
    }

    public Builder constants(List<TypedName> values) {
      constants.clear();
      constants.addAll(values);
      return this;
    }

    public Builder predicate(PredicateDeclaration value) {
      predicates.add(value);
      return this;
    }

    public Builder predicates(List<PredicateDeclaration> values) {
      predicates.clear();
      predicates.addAll(values);
      return this;
    }

    public Builder function(FunctionDeclaration value) {
      functions.add(value);
      return this;
    }

    public Builder functions(List<FunctionDeclaration> values) {
      functions.clear();
      functions.addAll(values);
      return this;
    }

    public Builder constraints(Formula value) {
      this.constraints = value;
      return this;
    }

    public Builder structure(Structure value) {
      structures.add(value);
      return this;
    }

    public Builder structures(List<Structure> values) {
      structures.clear();
      structures.addAll(values);
      return this;
    }

    public Builder span(SourceSpan value) {
      this.span = value;
      return this;
    }

    public Domain build() {
      return new Domain(
          name, requirements, context, types, constants, predicates, functions, constraints, structures,
          span);
    }
  }

  // The same construct wherever it was written: Structural leaves positions out.
  @Override public boolean equals(Object o) { return Structural.equal(this, o); }
  @Override public int hashCode() { return Structural.hash(this); }
}
