def log = new File(basedir, 'build.log').text
// Built with -T 2 (invoker.properties): Maven warns of goals not marked thread-safe; there is none.
assert log.contains('MultiThreadedBuilder')
assert !log.contains('not marked as thread-safe')
assert log.contains('pddls check: 2 files, 0 errors')
assert log.contains('pddls plan: scenario problem: a plan of 1 steps, valid')
assert log.contains('pddls plan: scenario no-scene: as expected (unsolvable)')
def resolved = new File(basedir, 'target/pddls/problem')
assert new File(resolved, 'domain.pddl').isFile()
assert new File(resolved, 'resolution.jsonld').isFile()
assert new File(resolved, 'problem.pddl').text.contains('(insertable CylindricalPillar_1 CylindricalHole_4)')
return true
