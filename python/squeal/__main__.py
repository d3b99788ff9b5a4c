from squeal.cli import main

main()
