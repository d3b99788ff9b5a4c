from squeal.cli import run

run()
