package org.pddls.core.check.internal;

import java.util.List;
import org.pddls.core.model.Arithmetic;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Expression;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.FunctionTerm;
import org.pddls.core.model.IsViolated;
import org.pddls.core.model.NumberLiteral;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.SpecialValue;
import org.pddls.core.model.Term;
import org.pddls.core.model.TypeHierarchy;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Variable;
import org.pddls.core.write.PddlWriter;

/**
 * Checks atoms, terms and numeric expressions against the declarations: undeclared predicates, functions,
 * constants, objects and variables, arities, and argument types. A type mismatch is reported only when it
 * is certain: an object whose every declared type is outside the parameter's, or a variable whose type is
 * unrelated to the parameter's (a more general variable may still be bound to a fitting object).
 */
final class TermChecker {

  /** The types a term may denote; {@code exact} for objects, whose types are known, not for variables. */
  private record TermType(List<String> keys, boolean exact) {}

  private final Pass pass;

  TermChecker(Pass pass) {
    this.pass = pass;
  }

  /** An atom of a formula, an effect or {@code :init}; {@code scope} null means ground (no variables). */
  void atom(Atom atom, Scope scope) {
    Symbols.Signature signature = pass.symbols.predicate(atom.predicate());
    if (signature == null) {
      String hint =
          pass.symbols.function(atom.predicate()) != null
              ? atom.predicate() + " is a function: compare it with (= ...) or declare a predicate"
              : "declare it in :predicates";
      pass.report.error(
          atom.span(), "undeclared-predicate", "undeclared predicate " + atom.predicate(), hint);
      atom.arguments().forEach(a -> term(a, scope));
      return;
    }
    arguments("predicate", signature, atom.arguments(), atom.span(), scope);
  }

  /** A function application, numeric or object-valued. */
  void functionTerm(FunctionTerm f, Scope scope) {
    Symbols.Signature signature = pass.symbols.functionSignature(f.function());
    if (signature == null) {
      pass.report.error(
          f.span(),
          "undeclared-function",
          "undeclared function " + f.function(),
          "declare it in :functions");
      f.arguments().forEach(a -> term(a, scope));
      return;
    }
    arguments("function", signature, f.arguments(), f.span(), scope);
  }

  private void arguments(
      String kind, Symbols.Signature signature, List<Term> arguments, org.pddls.core.model.SourceSpan span,
      Scope scope) {
    if (arguments.size() != signature.arity()) {
      pass.report.error(
          span,
          "arity-mismatch",
          kind + " " + signature.name() + " takes " + signature.arity() + " argument"
              + (signature.arity() == 1 ? "" : "s") + ", given " + arguments.size(),
          "check the declaration of " + signature.name());
    }
    for (int i = 0; i < arguments.size(); i++) {
      Term argument = arguments.get(i);
      boolean checked = i < signature.arity() && signature.checked()[i];
      if (argument instanceof ObjectName o) {
        // The hot path of large :init sections: one lookup, no allocation.
        Symbols.NamedObject object = pass.symbols.object(o.name());
        if (object == null) {
          undeclaredObject(o);
        } else if (checked
            && object.belongsTo() != null
            && !containsAny(object.belongsTo(), signature.parameterTypes().get(i))) {
          typeMismatch(signature, i, argument, object.typeKeys());
        }
        continue;
      }
      TermType actual = term(argument, scope);
      if (checked && actual != null && isCertainMismatch(actual, signature.parameterTypes().get(i))) {
        typeMismatch(signature, i, argument, actual.keys());
      }
    }
  }

  private static boolean containsAny(java.util.Set<String> set, List<String> keys) {
    for (String k : keys) {
      if (set.contains(k)) {
        return true;
      }
    }
    return false;
  }

  private void typeMismatch(Symbols.Signature signature, int i, Term argument, List<String> actual) {
    TypedName parameter = signature.parameters().get(i);
    pass.report.error(
        argument.span(),
        "type-mismatch",
        "argument " + (i + 1) + " of " + signature.name() + " is " + name(argument) + " of type "
            + String.join("|", actual) + ", but " + signature.name() + " expects "
            + PddlWriter.type(parameter.type()),
        "pass a " + PddlWriter.type(parameter.type()) + " or change the declaration");
  }

  /** Only for declared {@code expected} types; undeclared ones were reported where they were written. */
  private boolean isCertainMismatch(TermType actual, List<String> expected) {
    TypeHierarchy types = pass.types;
    if (!types.allDeclared(actual.keys())) {
      return false;
    }
    if (types.anySubtype(actual.keys(), expected)) {
      return false;
    }
    return actual.exact() || !types.anySubtype(expected, actual.keys());
  }

  /** Checks a term and tells what it may denote, or null when unknown (already reported). */
  private TermType term(Term term, Scope scope) {
    if (term instanceof Variable v) {
      TypedName bound = scope == null ? null : scope.lookup(v.name());
      if (bound == null) {
        pass.report.error(
            v.span(),
            "undeclared-variable",
            "variable " + v.name() + " is not bound here",
            scope == null
                ? "use an object: variables have no meaning here"
                : "declare it in :parameters or bind it with forall/exists");
        return null;
      }
      return new TermType(TypeHierarchy.keys(bound.type()), false);
    }
    if (term instanceof ObjectName o) {
      Symbols.NamedObject object = pass.symbols.object(o.name());
      if (object == null) {
        undeclaredObject(o);
        return null;
      }
      return new TermType(object.typeKeys(), true);
    }
    FunctionTerm f = (FunctionTerm) term;
    pass.require(f.span(), "object fluent " + f.function(), Requirements.OBJECT_FLUENTS);
    functionTerm(f, scope);
    FunctionDeclaration declaration = pass.symbols.function(f.function());
    return declaration == null || declaration.isNumeric()
        ? null
        : new TermType(TypeHierarchy.keys(declaration.type()), false);
  }

  /** A term where an object is expected (e.g. one side of {@code =}): checked, type not needed. */
  void objectTerm(Term term, Scope scope) {
    term(term, scope);
  }

  /** A numeric expression; a bare name is a 0-ary function, as {@code total-cost} often is. */
  void numeric(Expression e, Scope scope) {
    if (e instanceof NumberLiteral || e instanceof SpecialValue) {
      return;
    }
    if (e instanceof FunctionTerm f) {
      functionTerm(f, scope);
    } else if (e instanceof Arithmetic a) {
      a.operands().forEach(o -> numeric(o, scope));
    } else if (e instanceof IsViolated v) {
      if (!pass.preferences.contains(PddlNames.key(v.preference()))) {
        pass.report.error(
            v.span(),
            "undeclared-preference",
            "no preference named " + v.preference(),
            "name a preference of the goal or the constraints");
      }
    } else if (e instanceof ObjectName o) {
      if (pass.symbols.function(o.name()) == null && pass.symbols.object(o.name()) == null) {
        pass.report.error(
            o.span(), "undeclared-function", "undeclared function " + o.name(), "declare it in :functions");
      }
    } else {
      term((Term) e, scope);
    }
  }

  /** Whether an expression denotes a number (so {@code =} on it is a numeric comparison, not equality). */
  boolean isNumeric(Expression e) {
    if (e instanceof Variable) {
      return false;
    }
    if (e instanceof SpecialValue s) {
      return s.kind() != SpecialValue.Kind.UNDEFINED;
    }
    if (e instanceof FunctionTerm f) {
      FunctionDeclaration d = pass.symbols.function(f.function());
      return d == null || d.isNumeric();
    }
    if (e instanceof ObjectName o) {
      FunctionDeclaration d = pass.symbols.function(o.name());
      return pass.symbols.object(o.name()) == null && d != null && d.isNumeric();
    }
    return true;
  }

  private void undeclaredObject(ObjectName o) {
    if (pass.problem) {
      pass.report.error(
          o.span(),
          "undeclared-object",
          "undeclared object " + o.name(),
          "declare it in :objects of the problem or :constants of the domain");
    } else {
      pass.report.error(
          o.span(), "undeclared-constant", "undeclared constant " + o.name(), "declare it in :constants");
    }
  }

  private static String name(Term term) {
    if (term instanceof Variable v) {
      return v.name();
    }
    if (term instanceof ObjectName o) {
      return o.name();
    }
    return "(" + ((FunctionTerm) term).function() + " ...)";
  }
}
