;;; animal.clp -- a classic forward-chaining identification expert system,
;;; written for cellsup's CLIPS compatibility tests. The observations come
;;; from deffacts (the classic version asks the user with read).

(deftemplate observation
  "What we see of the animal."
  (slot attribute)
  (slot value))

(deftemplate conclusion
  (slot attribute)
  (slot value))

(deffacts the-animal
  (observation (attribute covering) (value hair))
  (observation (attribute diet) (value meat))
  (observation (attribute colour) (value tawny))
  (observation (attribute marks) (value dark-spots)))

(defrule mammal-by-hair
  (observation (attribute covering) (value hair))
  =>
  (assert (conclusion (attribute class) (value mammal))))

(defrule mammal-by-milk
  (observation (attribute gives) (value milk))
  =>
  (assert (conclusion (attribute class) (value mammal))))

(defrule bird-by-feathers
  (observation (attribute covering) (value feathers))
  =>
  (assert (conclusion (attribute class) (value bird))))

(defrule carnivore-by-diet
  (conclusion (attribute class) (value mammal))
  (observation (attribute diet) (value meat))
  =>
  (assert (conclusion (attribute order) (value carnivore))))

(defrule ungulate-by-hooves
  (conclusion (attribute class) (value mammal))
  (observation (attribute feet) (value hooves))
  =>
  (assert (conclusion (attribute order) (value ungulate))))

(defrule cheetah
  (conclusion (attribute order) (value carnivore))
  (observation (attribute colour) (value tawny))
  (observation (attribute marks) (value dark-spots))
  =>
  (assert (conclusion (attribute animal) (value cheetah))))

(defrule tiger
  (conclusion (attribute order) (value carnivore))
  (observation (attribute colour) (value tawny))
  (observation (attribute marks) (value black-stripes))
  =>
  (assert (conclusion (attribute animal) (value tiger))))

(defrule zebra
  (conclusion (attribute order) (value ungulate))
  (observation (attribute marks) (value black-stripes))
  =>
  (assert (conclusion (attribute animal) (value zebra))))

(defrule penguin
  (conclusion (attribute class) (value bird))
  (observation (attribute flies) (value no))
  (observation (attribute swims) (value yes))
  =>
  (assert (conclusion (attribute animal) (value penguin))))

(defrule report
  (declare (salience -10))
  (conclusion (attribute animal) (value ?a))
  =>
  (printout t "The animal is a " ?a "." crlf))

(defrule report-unknown
  (declare (salience -20))
  (not (conclusion (attribute animal)))
  =>
  (printout t "The animal could not be identified." crlf))
