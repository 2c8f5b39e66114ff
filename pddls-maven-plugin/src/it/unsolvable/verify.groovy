def log = new File(basedir, 'build.log').text
assert log.contains('pddls check: 2 files, 0 errors')
assert log.contains('scenario problem: expected solvable, but unsolvable: ')
assert log.contains('unreachable goal literals: ')
return true
