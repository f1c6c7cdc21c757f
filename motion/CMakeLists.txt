# motion/: bodies and words, no pixels. The fitted models, skeleton, command parser and timeline land
# here (issues 3 and 4). Rule enforced by tests/layering: nothing here includes an Embree or OIIO header.
